#pragma once
// The three range sensors at the apex (centre, left, right), as Algorithm 2 uses them: each
// reports the distance to the nearest obstacle or robot along its mounting angle, or its maximum
// range when nothing is within it.

#include <array>

#include "simulator/ray_hits.hpp"

namespace pe::sim {

std::array<double, 3> SenseRanges(const StaticRayCaster& caster, const RobotTargets& robots,
                                  int self, const Pose2& pose, const TriangleShape& shape,
                                  const SensorSpec& sensors);

}  // namespace pe::sim
