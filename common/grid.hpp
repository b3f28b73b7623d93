#pragma once
// A 2-D occupancy grid in the ROS map_server convention: cell (0, 0) is the lower-left cell, x to
// the right, y up; `origin` is the world position of cell (0, 0)'s lower-left corner. The
// simulator holds the true map in one; each agent holds its own belief in another.

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/geometry.hpp"

namespace pe {

enum class Cell : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

struct CellIndex {
  int x = 0;
  int y = 0;
  bool operator==(const CellIndex&) const = default;
};

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, double resolution_m, Vec2 origin,
                Cell fill = Cell::kUnknown);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return resolution_m_; }
  const Vec2& origin() const { return origin_; }
  double width_m() const { return width_ * resolution_m_; }
  double height_m() const { return height_ * resolution_m_; }

  bool InBounds(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  bool InBounds(const CellIndex& c) const { return InBounds(c.x, c.y); }
  bool ContainsWorld(const Vec2& p) const;

  Cell At(int ix, int iy) const { return cells_[Index(ix, iy)]; }
  Cell At(const CellIndex& c) const { return At(c.x, c.y); }
  void Set(int ix, int iy, Cell v) { cells_[Index(ix, iy)] = v; }
  void Set(const CellIndex& c, Cell v) { Set(c.x, c.y, v); }

  // Out-of-bounds cells count as occupied: the picture's border is a wall.
  bool IsOccupied(int ix, int iy) const {
    return !InBounds(ix, iy) || At(ix, iy) == Cell::kOccupied;
  }

  CellIndex WorldToCell(const Vec2& p) const {
    return {static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_m_)),
            static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_m_))};
  }
  Vec2 CellCenter(int ix, int iy) const {
    return {origin_.x() + (ix + 0.5) * resolution_m_, origin_.y() + (iy + 0.5) * resolution_m_};
  }
  Vec2 CellCenter(const CellIndex& c) const { return CellCenter(c.x, c.y); }

  const std::vector<Cell>& cells() const { return cells_; }
  std::size_t Index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(ix);
  }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  std::vector<Cell> cells_;
};

// Cells (row-major, grid.Index) reachable from `from` in 4-connected steps through cells for which
// open(x, y) holds (called only in bounds): 1 where reached; all 0 when `from` is out of bounds or
// not open. stop(x, y) is asked of each reached cell and ends the fill early when true. Used for
// "can the robot get there" checks over an inflated map.
template <class Open, class Stop>
std::vector<std::uint8_t> FloodFill4(const OccupancyGrid& grid, const CellIndex& from,
                                     const Open& open, const Stop& stop) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(grid.width()) * grid.height(), 0);
  if (!grid.InBounds(from.x, from.y) || !open(from.x, from.y)) return seen;
  std::vector<CellIndex> stack = {from};
  seen[grid.Index(from.x, from.y)] = 1;
  while (!stack.empty()) {
    const CellIndex c = stack.back();
    stack.pop_back();
    if (stop(c.x, c.y)) break;
    const CellIndex next[4] = {{c.x + 1, c.y}, {c.x - 1, c.y}, {c.x, c.y + 1}, {c.x, c.y - 1}};
    for (const CellIndex& n : next) {
      if (!grid.InBounds(n.x, n.y) || seen[grid.Index(n.x, n.y)] || !open(n.x, n.y)) continue;
      seen[grid.Index(n.x, n.y)] = 1;
      stack.push_back(n);
    }
  }
  return seen;
}

template <class Open>
std::vector<std::uint8_t> FloodFill4(const OccupancyGrid& grid, const CellIndex& from,
                                     const Open& open) {
  return FloodFill4(grid, from, open, [](int, int) { return false; });
}

// Amanatides & Woo's walk over unit cells: the cells a ray passes through, in order, 4-connected
// (at an exact corner it steps in y first), so that a one-pixel diagonal line of cells cannot be
// crossed without visiting one of its cells. Coordinates are in cells.
struct CellWalk {
  // Starts in the cell holding (gx, gy), at ray parameter t0, along the unit vector (dx, dy).
  CellWalk(double gx, double gy, double dx, double dy, double t0 = 0.0)
      : ix(static_cast<int>(std::floor(gx))),
        iy(static_cast<int>(std::floor(gy))),
        step_x(dx > 0 ? 1 : -1),
        step_y(dy > 0 ? 1 : -1),
        t(t0),
        inv_x(dx != 0.0 ? 1.0 / std::abs(dx) : kNever),
        inv_y(dy != 0.0 ? 1.0 / std::abs(dy) : kNever),
        t_max_x(dx != 0.0 ? t0 + (step_x > 0 ? ix + 1 - gx : gx - ix) * inv_x : kNever),
        t_max_y(dy != 0.0 ? t0 + (step_y > 0 ? iy + 1 - gy : gy - iy) * inv_y : kNever) {}

  // Into the next cell; t becomes the parameter where the ray enters it.
  void Step() {
    // Branch-free: which boundary comes next is a coin toss along a diagonal ray, and a
    // mispredicted branch per cell cost more than the selects.
    const bool along_x = t_max_x < t_max_y;
    t = along_x ? t_max_x : t_max_y;
    t_max_x += along_x ? inv_x : 0.0;
    t_max_y += along_x ? 0.0 : inv_y;
    ix += along_x ? step_x : 0;
    iy += along_x ? 0 : step_y;
  }

  static constexpr double kNever = 1e300;
  int ix, iy;
  int step_x, step_y;
  double t;                 // where the ray entered cell (ix, iy)
  double inv_x, inv_y;      // ray length per cell in x and in y
  double t_max_x, t_max_y;  // where the ray meets the next vertical / horizontal cell boundary
};

// Visits, in order, every cell that the ray from `origin` along the unit vector `dir` passes
// through (CellWalk), until `max_range_m` or until visit(ix, iy, t_enter_m) returns true.
// Returns the distance at which the visit stopped, or max_range_m.
template <typename Visitor>
double TraverseRay(const OccupancyGrid& grid, const Vec2& origin, const Vec2& dir,
                   double max_range_m, Visitor&& visit) {
  const double res = grid.resolution_m();
  CellWalk w((origin.x() - grid.origin().x()) / res, (origin.y() - grid.origin().y()) / res,
             dir.x(), dir.y());
  const double max_t = max_range_m / res;
  while (w.t <= max_t) {
    if (visit(w.ix, w.iy, w.t * res)) return w.t * res;
    w.Step();
  }
  return max_range_m;
}

// Distance from `origin` along `dir` to the first occupied (or out-of-bounds) cell, or
// max_range_m when there is none within range.
double CastRay(const OccupancyGrid& grid, const Vec2& origin, const Vec2& dir, double max_range_m);

// True when the triangle overlaps any occupied or out-of-bounds cell.
bool TriangleHitsOccupied(const OccupancyGrid& grid, const Triangle& tri);

}  // namespace pe
