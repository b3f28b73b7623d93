#pragma once
// Small hand-made belief maps for the planner tests.

#include "common/grid.hpp"

namespace pe::planner::test {

inline constexpr double kRes = 0.0254;  // 1 inch cells, as in the arena

// A free square map of n x n cells.
inline OccupancyGrid FreeMap(int n = 200) {
  return OccupancyGrid(n, n, kRes, Vec2::Zero(), Cell::kFree);
}

// Marks the cells whose centres lie in [x0, x1] x [y0, y1] (metres) occupied.
inline void FillBox(OccupancyGrid& g, double x0, double y0, double x1, double y1) {
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      const Vec2 c = g.CellCenter(ix, iy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) g.Set(ix, iy, Cell::kOccupied);
    }
  }
}

}  // namespace pe::planner::test
