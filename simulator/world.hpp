#pragma once
// The world: the true map and every robot's state, advanced one physics substep at a time.

#include <string>
#include <vector>

#include "common/grid.hpp"
#include "common/ray_caster.hpp"
#include "common/scenario.hpp"
#include "simulator/kinematics.hpp"

namespace pe::sim {

struct RobotState {
  Pose2 pose;
  Triangle footprint{};
  WheelSpeeds wheels;    // applied wheel speeds [m/s]
  bool blocked = false;  // the last substep was refused
  double distance_travelled_m = 0.0;
};

class World {
 public:
  // Keeps references: the scenario and the grid must outlive the world.
  World(const Scenario& scenario, const OccupancyGrid& grid);

  // Sets a robot's wheel speeds from a normalised command (saturated).
  void SetCommand(int robot, const WheelCommand& cmd);
  // Moves every robot by dt in index order. Returns true when a pursuer touched an evader.
  bool Substep(double dt_s);

  int num_robots() const { return static_cast<int>(robots_.size()); }
  const RobotState& robot(int i) const { return robots_[static_cast<std::size_t>(i)]; }
  const std::vector<Triangle>& footprints() const { return footprints_; }
  const std::vector<Role>& roles() const { return roles_; }
  const Scenario& scenario() const { return scenario_; }
  const OccupancyGrid& grid() const { return grid_; }
  // Ray casting on the true map (sensors).
  const StaticRayCaster& caster() const { return caster_; }

 private:
  const Scenario& scenario_;
  const OccupancyGrid& grid_;
  StaticRayCaster caster_;
  std::vector<RobotState> robots_;
  std::vector<Triangle> footprints_;  // mirrors robots_[i].footprint for the collision checks
  std::vector<Role> roles_;
};

}  // namespace pe::sim
