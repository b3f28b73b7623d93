#include "simulator/world.hpp"

#include <cmath>

#include "simulator/collision.hpp"

namespace pe::sim {

World::World(const Scenario& scenario, const OccupancyGrid& grid)
    : scenario_(scenario), grid_(grid), caster_(grid) {
  for (const RobotSpec& spec : scenario.robots) {
    RobotState s;
    s.pose = spec.start;
    s.footprint = TriangleVertices(spec.start, spec.shape);
    robots_.push_back(s);
    footprints_.push_back(s.footprint);
    roles_.push_back(spec.role);
  }
}

void World::SetCommand(int robot, const WheelCommand& cmd) {
  const auto i = static_cast<std::size_t>(robot);
  robots_[i].wheels = Saturate(cmd, scenario_.robots[i].max_wheel_speed_mps);
}

bool World::Substep(double dt_s) {
  bool captured = false;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    RobotState& r = robots_[i];
    const RobotSpec& spec = scenario_.robots[i];
    if (r.wheels.left_mps == 0.0 && r.wheels.right_mps == 0.0) {
      r.blocked = false;
      continue;
    }
    const Pose2 next = IntegrateDiffDrive(r.pose, r.wheels, spec.shape.base_m, dt_s);
    const Triangle tri = TriangleVertices(next, spec.shape);
    const MoveVerdict v = JudgeMove(grid_, tri, static_cast<int>(i), footprints_, roles_);
    if (v == MoveVerdict::kHitsObstacle || v == MoveVerdict::kHitsRobot) {
      r.blocked = true;
      continue;
    }
    r.blocked = false;
    r.distance_travelled_m += std::abs(0.5 * (r.wheels.left_mps + r.wheels.right_mps)) * dt_s;
    r.pose = next;
    r.footprint = tri;
    footprints_[i] = tri;
    if (v == MoveVerdict::kCaptures) captured = true;
  }
  return captured;
}

}  // namespace pe::sim
