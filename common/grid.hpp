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
  OccupancyGrid(int width, int height, double resolution_m, Vec2 origin, Cell fill = Cell::kUnknown);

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
  bool IsOccupied(int ix, int iy) const { return !InBounds(ix, iy) || At(ix, iy) == Cell::kOccupied; }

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

// Visits, in order, every cell that the ray from `origin` along the unit vector `dir` passes
// through (Amanatides & Woo), until `max_range_m` or until visit(ix, iy, t_enter_m) returns true.
// Steps are 4-connected, so a one-pixel diagonal line of cells cannot be crossed without visiting
// one of its cells. Returns the distance at which the visit stopped, or max_range_m.
template <typename Visitor>
double TraverseRay(const OccupancyGrid& grid, const Vec2& origin, const Vec2& dir,
                   double max_range_m, Visitor&& visit) {
  const double res = grid.resolution_m();
  const double gx = (origin.x() - grid.origin().x()) / res;
  const double gy = (origin.y() - grid.origin().y()) / res;
  int ix = static_cast<int>(std::floor(gx));
  int iy = static_cast<int>(std::floor(gy));
  const int step_x = dir.x() > 0 ? 1 : -1;
  const int step_y = dir.y() > 0 ? 1 : -1;
  constexpr double kInf = 1e300;
  const double inv_x = dir.x() != 0.0 ? 1.0 / std::abs(dir.x()) : kInf;
  const double inv_y = dir.y() != 0.0 ? 1.0 / std::abs(dir.y()) : kInf;
  // Distances (in cells) along the ray to the next vertical and horizontal cell boundary.
  double t_max_x = dir.x() != 0.0 ? ((step_x > 0 ? (ix + 1 - gx) : (gx - ix)) * inv_x) : kInf;
  double t_max_y = dir.y() != 0.0 ? ((step_y > 0 ? (iy + 1 - gy) : (gy - iy)) * inv_y) : kInf;
  const double max_t = max_range_m / res;
  double t = 0.0;
  while (t <= max_t) {
    if (visit(ix, iy, t * res)) return t * res;
    if (t_max_x < t_max_y) {
      t = t_max_x;
      t_max_x += inv_x;
      ix += step_x;
    } else {
      t = t_max_y;
      t_max_y += inv_y;
      iy += step_y;
    }
  }
  return max_range_m;
}

// Distance from `origin` along `dir` to the first occupied (or out-of-bounds) cell, or
// max_range_m when there is none within range.
double CastRay(const OccupancyGrid& grid, const Vec2& origin, const Vec2& dir, double max_range_m);

// True when the triangle overlaps any occupied or out-of-bounds cell.
bool TriangleHitsOccupied(const OccupancyGrid& grid, const Triangle& tri);

}  // namespace pe
