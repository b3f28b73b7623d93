#pragma once
// Hand-made scenarios and grids for the simulator's unit tests.

#include "common/grid.hpp"
#include "common/scenario.hpp"

namespace pe::sim::test {

constexpr double kRes = 0.0254;

// An all-free grid of n x n one-inch cells.
inline OccupancyGrid FreeGrid(int n = 300) {
  return OccupancyGrid(n, n, kRes, Vec2::Zero(), Cell::kFree);
}

inline RobotSpec Robot(const std::string& id, Role role, double x, double y, double theta_rad) {
  RobotSpec r;
  r.id = id;
  r.role = role;
  r.start = Pose2{x, y, theta_rad};
  return r;
}

// A pursuer P1 and an evader E1 with the default robots and sensors.
inline Scenario TwoRobots(const Pose2& p, const Pose2& e) {
  Scenario s;
  s.path = "test.yaml";
  s.goal.position = Vec2(0.5, 7.0);
  s.robots = {Robot("P1", Role::kPursuer, p.x, p.y, p.theta),
              Robot("E1", Role::kEvader, e.x, e.y, e.theta)};
  return s;
}

}  // namespace pe::sim::test
