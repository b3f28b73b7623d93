#include "agent/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "tests/agent/config_error.hpp"
#include "tests/support/process.hpp"

namespace pe::agent {
namespace {

TEST(AgentConfig, MinimalFileGetsTheDefaults) {
  const AgentConfig c = ParseAgentConfig("robot: {id: p1, role: pursuer}\n", "a.yaml");
  EXPECT_EQ(c.robot_id, "p1");
  EXPECT_EQ(c.role, Role::kPursuer);
  EXPECT_DOUBLE_EQ(c.footprint.length_m, 18 * kMetresPerInch);
  EXPECT_DOUBLE_EQ(c.max_wheel_speed_mps, 0.762);
  EXPECT_EQ(c.vision.rays, 180);
  EXPECT_DOUBLE_EQ(c.timing.tick_hz, 20.0);
  EXPECT_EQ(c.planner.settings.population, 16);
  EXPECT_EQ(c.planner.cycles_per_tick, 25);
  EXPECT_DOUBLE_EQ(c.watchdog.frame_timeout_s, 0.5);
  EXPECT_FALSE(c.goal.has_value());
  EXPECT_EQ(c.behaviour.pursuer_kind, PursuerKind::kPaper);
}

TEST(AgentConfig, SaveThenLoadGivesTheSameConfig) {
  AgentConfig c;
  c.robot_id = "evader";
  c.role = Role::kEvader;
  c.footprint = {0.5, 0.31};
  c.max_wheel_speed_mps = 0.8382;
  c.range_sensors[2] = {-40.0, 0.1 / 3.0};
  c.vision = {270.0, 91, 5.5};
  c.world = {10.0, 12.5, 0.05, -1.0, 2.0};
  c.goal = GoalConfig{1.0 / 3.0, 11.0, 0.25};
  c.timing.behaviour_hz = 7.0;
  c.seed = 18446744073709551615ULL;
  c.planner.settings.population = 32;
  c.planner.settings.arc_weight = 0.1 / 3.0;  // a library setting, exact through the file
  c.planner.settings.route_interval_cycles = 77;
  c.planner.cycles_per_tick = 50;
  c.planner.time_budget_ms = 2.5;
  c.control.lookahead_m = 0.7;
  c.watchdog = {0.25, 3.0, 9.0};
  c.behaviour.pursuer_kind = PursuerKind::kNaive;
  c.behaviour.evader_intent = EvaderIntent::kSurvive;
  c.behaviour.evader_kind = EvaderKind::kDirect;
  const std::string file = test::TempDir() + "/agent.yaml";
  SaveAgentConfig(c, file);
  const AgentConfig d = LoadAgentConfig(file);
  EXPECT_EQ(AgentConfigToYaml(d), AgentConfigToYaml(c));
  EXPECT_EQ(d.seed, c.seed);
  EXPECT_EQ(d.goal->x_m, 1.0 / 3.0);  // exact, not rounded
  EXPECT_EQ(d.range_sensors[2].max_m, 0.1 / 3.0);
  EXPECT_EQ(d.vision.rays, 91);
  EXPECT_EQ(d.world.origin_x_m, -1.0);
}

// Every planner library setting is reachable from the configuration (and so from --set), under
// its own name and with the library's range.
TEST(AgentConfig, EveryPlannerSettingIsReadWithItsRange) {
  const AgentConfig c = ParseAgentConfig(
      "robot: {id: p, role: pursuer}\nplanner: {collision_weight: 4, arc_weight: 0.5, "
      "penetration_weight: 3, flee_knots: 3, walk_probability: 0.2, switch_margin_m: 0.25, "
      "max_reverse_m: 2}",
      "a.yaml");
  const planner::PlannerSettings& s = c.planner.settings;
  EXPECT_EQ(s.collision_weight, 4.0);
  EXPECT_EQ(s.arc_weight, 0.5);
  EXPECT_EQ(s.penetration_weight, 3.0);
  EXPECT_EQ(s.flee_knots, 3);
  EXPECT_EQ(s.walk_probability, 0.2);
  EXPECT_EQ(s.switch_margin_m, 0.25);
  EXPECT_EQ(s.max_reverse_m, 2.0);
  EXPECT_EQ(s.population, planner::PlannerSettings{}.population);  // the rest keep the defaults
  // Every field of the library's table is printed, so --set finds it.
  const std::string yaml = AgentConfigToYaml(c);
  for (const auto& f : planner::PlannerFields()) {
    EXPECT_NE(yaml.find(std::string("  ") + f.name + ":"), std::string::npos) << f.name;
  }
  EXPECT_EQ(ErrorOf("robot: {id: p, role: pursuer}\nplanner: {walk_probability: 0.9}"),
            "a.yaml: planner.walk_probability: value 0.9 is outside [0, 0.5]");
}

TEST(AgentConfig, BadFieldsAreNamed) {
  EXPECT_EQ(ErrorOf("robot: {role: pursuer}"), "a.yaml: robot.id: missing required field");
  EXPECT_EQ(ErrorOf("robot: {id: p, role: cat}"),
            "a.yaml: robot.role: expected 'pursuer' or 'evader', got 'cat'");
  EXPECT_EQ(ErrorOf("robot: {id: p, role: pursuer, max_wheel_speed_mps: -1}"),
            "a.yaml: robot.max_wheel_speed_mps: value -1 is outside (0, 20]");
  EXPECT_EQ(ErrorOf("robot: {id: e, role: evader}"),
            "a.yaml: goal: missing required field (the evader must know its goal)");
  EXPECT_EQ(ErrorOf("robot: {id: p, role: pursuer}\ngoal: {x_m: 1, y_m: 1}"),
            "a.yaml: goal: the pursuer does not know the evader's goal; remove this block");
  EXPECT_EQ(ErrorOf("robot: {id: p, role: pursuer}\nsensors: {vision_rays: many}"),
            "a.yaml: sensors.vision_rays: expected an integer, got 'many'");
  EXPECT_EQ(ErrorOf("robot: {id: p, role: pursuer}\nseed: -3"),
            "a.yaml: seed: expected an unsigned 64-bit integer, got '-3'");
  EXPECT_EQ(ErrorOf("robot: {id: p, role: pursuer}\ntiming: {tick_hz: 0}"),
            "a.yaml: timing.tick_hz: value 0 is outside (0, 1000]");
  EXPECT_EQ(ErrorOf("robot: {id: p, role: pursuer}\nbehaviour: {pursuer_kind: smart}"),
            "a.yaml: behaviour.pursuer_kind: expected 'paper' or 'naive', got 'smart'");
  EXPECT_EQ(ErrorOf("robot: {id: e, role: evader}\ngoal: {x_m: 1, y_m: 1}\n"
                    "behaviour: {evader_intent: win}"),
            "a.yaml: behaviour.evader_intent: expected 'goal' or 'survive', got 'win'");
  EXPECT_EQ(ErrorOf("robot: {id: e, role: evader}\ngoal: {x_m: 1, y_m: 1}\n"
                    "behaviour: {evader_kind: sly}"),
            "a.yaml: behaviour.evader_kind: expected 'paper' or 'direct', got 'sly'");
  EXPECT_EQ(ErrorOf("[1, 2]"), "a.yaml: expected a YAML mapping at the top level");
  try {
    LoadAgentConfig("/nonexistent/agent.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/agent.yaml: file not found");
  }
}

}  // namespace
}  // namespace pe::agent
