#include "agent/tasks/mapping_task.hpp"

#include <cmath>

namespace pe::agent {

void IntegrateRays(const SensorFrame& frame, OccupancyGrid& grid,
                   std::vector<CellIndex>* newly_occupied) {
  const Vec2 origin = frame.pose.position();
  // The end cell is the one holding the point just past the reported distance: the simulator
  // reports where the ray enters the obstacle's cell, and float distances are good to ~1e-5 cell.
  const double tol = 1e-3 * grid.resolution_m();
  for (const VisionRay& r : frame.rays) {
    const double a = frame.pose.theta + r.angle_rad;
    const Vec2 dir(std::cos(a), std::sin(a));
    const double end = r.distance_m + tol;
    CellIndex prev{0, 0};
    bool have_prev = false;
    bool closed = false;
    TraverseRay(grid, origin, dir, end + 2.0 * grid.resolution_m(),
                [&](int ix, int iy, double t_enter_m) {
                  if (t_enter_m > end) return true;  // prev is the end cell
                  if (have_prev && grid.At(prev) == Cell::kUnknown) grid.Set(prev, Cell::kFree);
                  if (!grid.InBounds(ix, iy)) {
                    closed = true;  // left the grid: nothing more to mark
                    return true;
                  }
                  prev = {ix, iy};
                  have_prev = true;
                  return false;
                });
    if (closed || !have_prev) continue;
    switch (r.hit) {
      case RayHit::kObstacle:
        if (newly_occupied && grid.At(prev) != Cell::kOccupied) newly_occupied->push_back(prev);
        grid.Set(prev, Cell::kOccupied);
        break;
      case RayHit::kNothing:
        if (grid.At(prev) == Cell::kUnknown) grid.Set(prev, Cell::kFree);
        break;
      case RayHit::kRobot:
        break;  // robots are not obstacles, and the cell is not seen through
    }
  }
}

}  // namespace pe::agent
