#pragma once
// The colour vision scanner: rays from the centroid over the field of view, each reporting the
// distance and what it hit (nothing, an obstacle, or a robot by index).

#include <vector>

#include "simulator/ray_hits.hpp"

namespace pe::sim {

class VisionScanner {
 public:
  explicit VisionScanner(const SensorSpec& sensors);

  // Ray angles relative to the heading [rad]. A full circle starts at -pi and includes 0; a
  // narrower field spans [-fov/2, fov/2] edge to edge.
  const std::vector<double>& angles_rad() const { return angles_rad_; }
  double range_m() const { return range_m_; }

  // Fills `out` (resized to the ray count; no allocation once sized).
  void Scan(const StaticRayCaster& caster, const RobotTargets& robots, int self, const Pose2& pose,
            std::vector<RayHit>& out) const;

 private:
  std::vector<double> angles_rad_;
  double range_m_;
};

}  // namespace pe::sim
