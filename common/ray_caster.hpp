#pragma once
// Fast ray casting on a map that does not change (the simulator's true map). It gives exactly
// CastRay's answer (the first occupied or out-of-bounds cell that the 4-connected traversal
// meets), but leaps over open space by sphere tracing on a distance field built once, and walks
// cell by cell (Amanatides & Woo) only near obstacles, so that a ray across an open room costs a
// few steps instead of hundreds.

#include <cstdint>
#include <vector>

#include "common/grid.hpp"

namespace pe {

class StaticRayCaster {
 public:
  // Keeps a reference: `grid` must outlive the caster and must not change.
  explicit StaticRayCaster(const OccupancyGrid& grid);

  // Distance from `origin` along the unit vector `dir` to the first occupied (or out-of-bounds)
  // cell, or max_range_m: the same as CastRay(grid, origin, dir, max_range_m).
  double Cast(const Vec2& origin, const Vec2& dir, double max_range_m) const;

  const OccupancyGrid& grid() const { return *grid_; }

 private:
  // Padded cell (ix + 1, iy + 1): 0 for an occupied cell (the padding ring is occupied, so the
  // map's border is a wall), else 1 + how many whole cells a ray may leap from any point of the
  // cell without passing an occupied one (capped). One byte per cell keeps the table in cache,
  // which matters more than the leaps: a float table made casting slower than plain traversal.
  int Room(int ix, int iy) const {
    return room_[static_cast<std::size_t>(iy + 1) * padded_width_ +
                 static_cast<std::size_t>(ix + 1)];
  }

  const OccupancyGrid* grid_;
  int padded_width_ = 0;
  std::vector<std::uint8_t> room_;
};

}  // namespace pe
