#pragma once
// Writes one agent configuration per robot of a scenario: what that robot knows before it starts
// (its footprint, wheels, sensors, the world's bounds but not its content, the evader's goal, its
// seed). pe_run writes these for every episode; `pe_run SCENARIO --write-configs DIR` writes them
// for starting the agents by hand.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "agent/config.hpp"
#include "common/grid.hpp"
#include "common/scenario.hpp"

namespace pe::launch {

struct AgentConfigFile {
  std::string id;
  std::string role;
  std::string path;
};

struct WrittenConfigs {
  std::int64_t seed = 0;  // the episode seed used
  std::vector<AgentConfigFile> agents;
};

// What `robot` of the scenario knows before it starts: its body, sensors, the world's bounds and
// resolution (not its content), the evader's goal, its seed (pe::AgentSeed, common/agent_seed.hpp).
// In-process tools use it directly.
agent::AgentConfig AgentConfigFor(const Scenario& scenario, const RobotSpec& robot,
                                  const OccupancyGrid& grid, std::int64_t episode_seed);

// `overrides` maps "section.key" (e.g. "planner.cycles_per_tick") to a YAML value applied to every
// agent's configuration. Throws InputError for a bad scenario or override.
WrittenConfigs WriteAgentConfigs(const std::string& scenario_path, std::optional<std::int64_t> seed,
                                 const std::map<std::string, std::string>& overrides,
                                 const std::string& dir);

}  // namespace pe::launch
