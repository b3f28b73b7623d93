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
    // The commanded arc first. Where it would touch something, the wheels slip: the robot makes
    // the translation or the rotation part of the move alone, if either is free, the way a real
    // robot pressed against a wall still slides along it or pivots off it. Refusing the whole
    // move froze robots whose flank touched a wall: every command, backing off included, was
    // refused. Nothing ever overlaps an obstacle either way.
    const double v_mps = 0.5 * (r.wheels.left_mps + r.wheels.right_mps);
    const double half_turn_mps = 0.5 * (r.wheels.right_mps - r.wheels.left_mps);
    const WheelSpeeds tries[] = {r.wheels, {v_mps, v_mps}, {-half_turn_mps, half_turn_mps}};
    bool moved = false;
    bool slipped = false;
    Pose2 next;
    Triangle tri{};
    MoveVerdict v = MoveVerdict::kHitsObstacle;
    double travelled_m = 0.0;
    for (const WheelSpeeds& w : tries) {
      if (&w != &tries[0]) slipped = true;
      if (w.left_mps == 0.0 && w.right_mps == 0.0) continue;
      next = IntegrateDiffDrive(r.pose, w, spec.shape.base_m, dt_s);
      tri = TriangleVertices(next, spec.shape);
      v = JudgeMove(grid_, tri, static_cast<int>(i), footprints_, roles_);
      if (v != MoveVerdict::kHitsObstacle && v != MoveVerdict::kHitsRobot) {
        moved = true;
        travelled_m = std::abs(0.5 * (w.left_mps + w.right_mps)) * dt_s;
        break;
      }
    }
    if (!moved) {
      r.blocked = true;
      continue;
    }
    r.blocked = slipped;  // the command could not be carried out as given
    r.distance_travelled_m += travelled_m;
    r.pose = next;
    r.footprint = tri;
    footprints_[i] = tri;
    if (v == MoveVerdict::kCaptures) captured = true;
  }
  return captured;
}

}  // namespace pe::sim
