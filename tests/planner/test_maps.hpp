#pragma once
// Small hand-made belief maps for the planner tests.

#include <cstdint>

#include "agent/planner/planner.hpp"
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

// A dead-end corridor: walls side_m thick either side of [lo_x_m, hi_x_m] from y_open_m up to
// y_top_m, closed at the top by a wall top_m thick, open below.
inline void FillDeadEnd(OccupancyGrid& g, double lo_x_m, double hi_x_m, double y_open_m,
                        double y_top_m, double side_m = 0.1, double top_m = 0.1) {
  FillBox(g, lo_x_m - side_m, y_open_m, lo_x_m, y_top_m);                  // left wall
  FillBox(g, hi_x_m, y_open_m, hi_x_m + side_m, y_top_m);                  // right wall
  FillBox(g, lo_x_m - side_m, y_top_m - top_m, hi_x_m + side_m, y_top_m);  // closed top
}

// A planner for the paper's robot with the agent's 5 cm margin, started at `start` (knot 0) and
// heading for `goal`.
inline Planner PlannerFor(PlannerSettings settings, const Pose2& start, const Vec2& goal,
                          std::uint64_t seed) {
  settings.clearance_margin_m = 0.05;
  Planner planner(settings, TriangleShape{}, seed);
  planner.SetStart(start);
  planner.SetGoal(goal);
  return planner;
}

}  // namespace pe::planner::test
