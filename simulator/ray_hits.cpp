#include "simulator/ray_hits.hpp"

#include <cmath>

namespace pe::sim {

RayHit CastSensorRay(const StaticRayCaster& caster, const RobotTargets& robots, int self,
                     const Vec2& origin, const Vec2& dir, double max_range_m) {
  RayHit hit;
  hit.distance_m = caster.Cast(origin, dir, max_range_m);
  hit.kind = hit.distance_m < max_range_m ? HitKind::kObstacle : HitKind::kNothing;
  const std::vector<Triangle>& tris = *robots.footprints;
  for (std::size_t j = 0; j < tris.size(); ++j) {
    if (static_cast<int>(j) == self) continue;
    // Disc rejection: the ray's closest approach to the robot's centre.
    const Vec2 to_c = (*robots.centres)[j] - origin;
    const double along = to_c.dot(dir);
    const double r = (*robots.radii)[j];
    if (along < -r || along - r > hit.distance_m) continue;
    const double perp = dir.x() * to_c.y() - dir.y() * to_c.x();
    if (std::abs(perp) > r) continue;
    const auto d = RayTriangleDistance(origin, dir, tris[j], hit.distance_m);
    if (d && *d <= hit.distance_m) {
      hit.distance_m = *d;
      hit.kind = HitKind::kRobot;
      hit.robot = static_cast<int>(j);
    }
  }
  return hit;
}

}  // namespace pe::sim
