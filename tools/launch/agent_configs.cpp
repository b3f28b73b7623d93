#include "tools/launch/agent_configs.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "agent/config.hpp"
#include "agent/settings_schema.hpp"
#include "common/agent_seed.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"

namespace pe::launch {

agent::AgentConfig AgentConfigFor(const Scenario& s, const RobotSpec& robot,
                                  const OccupancyGrid& grid, std::int64_t episode_seed) {
  agent::AgentConfig c;
  c.robot_id = robot.id;
  c.role = robot.role == Role::kPursuer ? agent::Role::kPursuer : agent::Role::kEvader;
  c.footprint = robot.shape;
  c.max_wheel_speed_mps = robot.max_wheel_speed_mps;
  for (int i = 0; i < 3; ++i) {
    c.range_sensors[i] = {RadToDeg(s.sensors.range_angles_rad[i]), s.sensors.range_max_m[i]};
  }
  c.vision = {RadToDeg(s.sensors.vision_fov_rad), s.sensors.vision_rays, s.sensors.vision_range_m};
  // The world's bounds and resolution, never its content: the agent explores it.
  c.world = {grid.width_m(), grid.height_m(), grid.resolution_m(), grid.origin().x(),
             grid.origin().y()};
  if (robot.role == Role::kEvader) {
    c.goal = agent::GoalConfig{s.goal.position.x(), s.goal.position.y(), s.goal.radius_m};
    if (s.intent == EvaderIntent::kSurvive) {
      c.behaviour.evader_intent = agent::EvaderIntent::kSurvive;
    }
  }
  c.timing.tick_hz = s.tick_hz;
  c.seed = AgentSeed(static_cast<std::uint64_t>(episode_seed), robot.id);
  return c;
}

namespace {

// Applies "section.key" -> YAML value overrides and validates the result like pe_agent will.
std::string ApplyOverrides(const std::string& yaml_text,
                           const std::map<std::string, std::string>& overrides) {
  if (overrides.empty()) return yaml_text;
  YAML::Node root = YAML::Load(yaml_text);
  for (const auto& [path, value] : overrides) {
    const auto dot = path.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == path.size()) {
      throw InputError("--set " + path + ": expected section.key=value");
    }
    if (!agent::FindSetting(path)) {
      const std::string near = agent::NearestSettingKey(path);
      throw InputError("--set " + path + ": no such agent setting" +
                       (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    // The mapping that holds it ("sensors.range_left.max_m" lies in a nested one).
    YAML::Node holder = root;
    std::string key = path;
    for (std::size_t d = key.find('.'); d != std::string::npos; d = key.find('.')) {
      const YAML::Node next = holder[key.substr(0, d)];
      if (!next || !next.IsMap()) {
        throw InputError("--set " + path + ": not in this agent's configuration");
      }
      holder.reset(next);
      key = key.substr(d + 1);
    }
    try {
      holder[key] = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      throw InputError("--set " + path + ": not a YAML value: " + value);
    }
  }
  YAML::Emitter out;
  out << root;
  const std::string text = out.c_str();
  (void)agent::ParseAgentConfig(text, "--set overrides");  // same checks as pe_agent's
  return text + "\n";
}

}  // namespace

WrittenConfigs WriteAgentConfigs(const std::string& scenario_path, std::optional<std::int64_t> seed,
                                 const std::map<std::string, std::string>& overrides,
                                 const std::string& dir) {
  const Scenario scenario = LoadScenario(scenario_path);
  const MapData map = LoadMap(scenario.map_path);
  CheckScenarioOnMap(scenario, map.grid);
  WrittenConfigs written;
  written.seed = seed.value_or(static_cast<std::int64_t>(scenario.seed));
  for (const RobotSpec& robot : scenario.robots) {
    const agent::AgentConfig config = AgentConfigFor(scenario, robot, map.grid, written.seed);
    const std::string path =
        (std::filesystem::path(dir) / ("agent_" + robot.id + ".yaml")).string();
    const std::string text = ApplyOverrides(agent::AgentConfigToYaml(config), overrides);
    std::ofstream out(path);
    out << text;
    if (!out) throw InputError(path + ": cannot write the agent configuration");
    written.agents.push_back({robot.id, RoleName(robot.role), path});
  }
  return written;
}

}  // namespace pe::launch
