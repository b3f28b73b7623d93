#include "agent/reactive/known_obstacles.hpp"

#include <cmath>

namespace pe::agent {

std::array<RangeReading, 3> UnexplainedReadings(const std::array<RangeReading, 3>& ranges,
                                                const Pose2& pose, const TriangleShape& footprint,
                                                const OccupancyGrid& belief) {
  std::array<RangeReading, 3> out = ranges;
  if (belief.cells().empty()) return out;
  const Vec2 apex = TriangleVertices(pose, footprint)[0];
  for (RangeReading& r : out) {
    if (!(r.distance_m > 0.0 && r.distance_m < r.max_m)) continue;
    const double a = pose.theta + r.angle_rad;
    const Vec2 hit = apex + r.distance_m * Vec2(std::cos(a), std::sin(a));
    const CellIndex c = belief.WorldToCell(hit);
    // The hit lies on the cell's boundary: the obstacle is the cell or one of its neighbours.
    bool known = false;
    for (int dy = -1; dy <= 1 && !known; ++dy) {
      for (int dx = -1; dx <= 1 && !known; ++dx) {
        known = !belief.InBounds(c.x + dx, c.y + dy) || belief.IsOccupied(c.x + dx, c.y + dy);
      }
    }
    if (known) r.distance_m = r.max_m;
  }
  return out;
}

}  // namespace pe::agent
