#include "simulator/vision.hpp"

#include <cmath>

namespace pe::sim {

VisionScanner::VisionScanner(const SensorSpec& sensors) : range_m_(sensors.vision_range_m) {
  const int n = sensors.vision_rays;
  const double fov = sensors.vision_fov_rad;
  angles_rad_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    double a = 0.0;
    if (fov >= 2.0 * kPi - 1e-9) {
      a = -kPi + 2.0 * kPi * i / n;
    } else if (n > 1) {
      a = -0.5 * fov + fov * i / (n - 1);
    }
    angles_rad_[static_cast<std::size_t>(i)] = a;
  }
}

void VisionScanner::Scan(const StaticRayCaster& caster, const RobotTargets& robots, int self,
                         const Pose2& pose, std::vector<RayHit>& out) const {
  out.resize(angles_rad_.size());
  for (std::size_t i = 0; i < angles_rad_.size(); ++i) {
    const double a = pose.theta + angles_rad_[i];
    out[i] = CastSensorRay(caster, robots, self, pose.position(), Vec2(std::cos(a), std::sin(a)),
                           range_m_);
  }
}

}  // namespace pe::sim
