#include "agent/tasks/mapping_task.hpp"

#include <cmath>

namespace pe::agent {

void IntegrateRays(const SensorFrame& frame, OccupancyGrid& grid) {
  const Vec2 origin = frame.pose.position();
  // Ray distances arrive as floats; the simulator reports the distance at which the ray enters
  // the obstacle's cell, so the hit cell is the one entered within this tolerance of it.
  const double eps = 0.25 * grid.resolution_m();
  for (const VisionRay& r : frame.rays) {
    const double a = frame.pose.theta + r.angle_rad;
    const Vec2 dir(std::cos(a), std::sin(a));
    const bool obstacle = r.hit == RayHit::kObstacle;
    const double d = r.distance_m;
    TraverseRay(grid, origin, dir, d + eps, [&](int ix, int iy, double t_enter_m) {
      if (!grid.InBounds(ix, iy)) return true;
      if (t_enter_m < d - eps) {
        if (grid.At(ix, iy) == Cell::kUnknown) grid.Set(ix, iy, Cell::kFree);
        return false;
      }
      if (obstacle) grid.Set(ix, iy, Cell::kOccupied);
      return true;
    });
  }
}

}  // namespace pe::agent
