#pragma once
// Hand-made sensor frames for agent tests: rays cast in a small known grid and against one other
// robot's triangle, the way a simulator (or a real scanner) would report them.

#include <optional>
#include <string>

#include "agent/config.hpp"
#include "agent/hal/sensor_frame.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent::fake {

// Defaults of docs/DESIGN.md section 10 on a 600 x 600 in world; the evader gets a goal top left.
AgentConfig TestConfig(Role role, const std::string& id);

struct TestWorld {
  OccupancyGrid grid;
  std::optional<Pose2> other;  // the other robot, if any
  TriangleShape other_shape;
  RobotClass other_class = RobotClass::kEvader;
  std::string other_id = "evader";
};

// An empty world with the config's bounds; walls can be added with Fill().
TestWorld EmptyWorld(const AgentConfig& c);
void FillBox(OccupancyGrid& grid, const Vec2& lo, const Vec2& hi);

SensorFrame MakeFrame(const AgentConfig& c, const TestWorld& w, const Pose2& pose,
                      std::int64_t tick, std::int64_t nonce = 42);

}  // namespace pe::agent::fake
