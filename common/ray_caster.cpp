#include "common/ray_caster.hpp"

#include <algorithm>
#include <cmath>

#include "common/distance_transform.hpp"

namespace pe {
namespace {

constexpr double kHalfDiagonal = 0.70710678118654752;  // [cells]
// A leap from a point p of cell c, whose centre lies D cells from the nearest occupied centre,
// is safe up to D - 2 * kHalfDiagonal (the nearest occupied square is at least D - kHalfDiagonal
// from c's centre, and p lies within kHalfDiagonal of it). Leaping a cell less keeps every cell
// that the ray touches around the landing point free, whichever way a corner is rounded.
constexpr double kLeapSlack = 2.0 * kHalfDiagonal + 1.0;  // [cells]
// Shorter leaps are not worth their cost: walk cell by cell instead.
constexpr int kMinLeap = 2;  // [cells]

}  // namespace

StaticRayCaster::StaticRayCaster(const OccupancyGrid& grid) : grid_(&grid) {
  const int pw = grid.width() + 2;
  const int ph = grid.height() + 2;
  padded_width_ = pw;
  std::vector<std::uint8_t> site(static_cast<std::size_t>(pw) * static_cast<std::size_t>(ph), 1);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      site[static_cast<std::size_t>(y + 1) * pw + static_cast<std::size_t>(x + 1)] =
          grid.At(x, y) == Cell::kOccupied;
    }
  }
  const std::vector<float> dist = DistanceToSites(site, pw, ph);
  room_.resize(dist.size());
  for (std::size_t i = 0; i < dist.size(); ++i) {
    if (site[i]) {
      room_[i] = 0;
      continue;
    }
    const double leap = std::clamp(std::floor(dist[i] - kLeapSlack), 0.0, 254.0);
    room_[i] = static_cast<std::uint8_t>(1 + static_cast<int>(leap));
  }
}

double StaticRayCaster::Cast(const Vec2& origin, const Vec2& dir, double max_range_m) const {
  const OccupancyGrid& grid = *grid_;
  const double res = grid.resolution_m();
  const double gx = (origin.x() - grid.origin().x()) / res;
  const double gy = (origin.y() - grid.origin().y()) / res;
  // CastRay looks at the origin's cell first, and off the map is occupied.
  if (!(gx >= 0.0 && gy >= 0.0 && gx < grid.width() && gy < grid.height())) return 0.0;
  const double max_t = max_range_m / res;

  double t = 0.0;  // [cells] along the ray
  for (;;) {
    // Every point visited here lies on the map (leaps keep a cell clear of the border), so
    // truncation is floor.
    const double px = gx + dir.x() * t;
    const double py = gy + dir.y() * t;
    const int room = Room(static_cast<int>(px), static_cast<int>(py));
    if (room == 0) return t * res;  // the origin lies in an obstacle
    if (room - 1 >= kMinLeap) {
      t += room - 1;
      if (t > max_t) return max_range_m;
      continue;
    }
    // Near an obstacle: cell by cell from the point at t until a hit, the range, or a cell
    // with room to leap again.
    CellWalk w(px, py, dir.x(), dir.y(), t);
    int leap_cells = 0;  // > 0: room found to leap again, from the cell the walk stopped in
    for (int walked = 0; w.t <= max_t; ++walked) {
      const int r = Room(w.ix, w.iy);
      if (r == 0) return w.t * res;
      // Leap from here (not from the outer loop, which might round t back into the last cell).
      if (walked > 0 && r - 1 >= kMinLeap) {
        leap_cells = r - 1;
        break;
      }
      w.Step();
    }
    t = w.t + leap_cells;
    if (leap_cells == 0 || t > max_t) return max_range_m;
  }
}

}  // namespace pe
