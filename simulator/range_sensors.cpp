#include "simulator/range_sensors.hpp"

#include <cmath>

namespace pe::sim {

std::array<double, 3> SenseRanges(const StaticRayCaster& caster, const RobotTargets& robots,
                                  int self, const Pose2& pose, const TriangleShape& shape,
                                  const SensorSpec& sensors) {
  const Vec2 apex = ApexPosition(pose, shape);
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) {
    const double a = pose.theta + sensors.range_angles_rad[i];
    const Vec2 dir(std::cos(a), std::sin(a));
    out[i] = CastSensorRay(caster, robots, self, apex, dir, sensors.range_max_m[i]).distance_m;
  }
  return out;
}

}  // namespace pe::sim
