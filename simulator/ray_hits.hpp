#pragma once
// One ray against the picture and the other robots' triangles: shared by the range sensors and the
// vision scanner.

#include <cstdint>
#include <vector>

#include "common/grid.hpp"
#include "common/ray_caster.hpp"
#include "common/scenario.hpp"

namespace pe::sim {

enum class HitKind : std::int8_t { kNothing = 0, kObstacle = 1, kRobot = 2 };

struct RayHit {
  double distance_m = 0.0;
  HitKind kind = HitKind::kNothing;
  int robot = -1;  // world index of the robot hit, else -1
};

// Robots' footprints with bounding discs for a cheap rejection before the exact test.
struct RobotTargets {
  const std::vector<Triangle>* footprints = nullptr;
  const std::vector<Vec2>* centres = nullptr;
  const std::vector<double>* radii = nullptr;
};

// Casts from `origin` along the unit `dir` up to `max_range_m`, skipping robot `self`.
RayHit CastSensorRay(const StaticRayCaster& caster, const RobotTargets& robots, int self,
                     const Vec2& origin, const Vec2& dir, double max_range_m);

}  // namespace pe::sim
