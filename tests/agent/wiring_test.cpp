// The paper's agent wired into the firmware: behaviour adapters, the planner task, the ablation
// switches and the end-of-run summary.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agent/adapters/behaviour_adapters.hpp"
#include "agent/firmware.hpp"
#include "agent/parts.hpp"
#include "agent/summary.hpp"
#include "agent/tasks/planner_task.hpp"
#include "test_world.hpp"
#include "tests/support/process.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;

// A firmware with the paper's parts in an empty 600 x 600 in world, and the other robot placed
// where the test wants it.
struct Rig {
  explicit Rig(Role role) : config(fake::TestConfig(role, role == Role::kEvader ? "E" : "P")) {
    config.behaviour.explore_seeds = 32;  // keep Algorithm 3 cheap in unit tests
    world = fake::EmptyWorld(config);
    world.other_class = role == Role::kEvader ? RobotClass::kPursuer : RobotClass::kEvader;
    world.other_id.assign(1, role == Role::kEvader ? 'P' : 'E');
  }
  void Start() { fw = std::make_unique<Firmware>(config, std::nullopt, MakeFirmwareParts(config)); }
  // One frame as the LCM driver handles it: the command, then the deliberation.
  void Step() {
    fw->Handle(fake::MakeFrame(config, world, pose, tick++));
    fw->Deliberate();
  }
  const AgentState& state() const { return fw->state(); }

  AgentConfig config;
  fake::TestWorld world;
  Pose2 pose{300 * kIn, 300 * kIn, DegToRad(90)};
  std::unique_ptr<Firmware> fw;
  std::int64_t tick = 0;
};

// The behaviours' weights and thresholds in the configuration reach the behaviour layers.
TEST(Wiring, BehaviourWeightsReachTheBehaviours) {
  AgentConfig c = ParseAgentConfig(
      "robot: {id: p, role: pursuer}\nbehaviour: {unknown_weight: 2.5, explore_min_hop_m: 0.5, "
      "score_change: 0.3, keep_margin: 0.2, smart_seeding_timeout_s: 7, resume_after_s: 9}",
      "a.yaml");
  const behaviour::PursuerSettings p = PursuerSettingsFor(c);
  EXPECT_EQ(p.unknown_weight, 2.5);
  EXPECT_EQ(p.explore_min_hop_m, 0.5);
  EXPECT_EQ(p.score_change, 0.3);
  EXPECT_EQ(p.keep_margin, 0.2);
  EXPECT_EQ(p.smart_seeding_timeout_s, 7.0);
  const behaviour::EvaderSettings e = EvaderSettingsFor(c);
  EXPECT_EQ(e.score_change, 0.3);
  EXPECT_EQ(e.keep_margin, 0.2);
  EXPECT_EQ(e.resume_after_s, 9.0);
  // The defaults are the behaviours' own.
  const AgentConfig d = ParseAgentConfig("robot: {id: p, role: pursuer}", "a.yaml");
  EXPECT_EQ(PursuerSettingsFor(d).unknown_weight, behaviour::PursuerSettings{}.unknown_weight);
  EXPECT_EQ(PursuerSettingsFor(d).score_change, behaviour::PursuerSettings{}.score_change);
  EXPECT_EQ(EvaderSettingsFor(d).keep_margin, behaviour::EvaderSettings{}.keep_margin);
}

TEST(Wiring, EvaderGoesToItsGoalOnThePlannersPath) {
  Rig rig(Role::kEvader);
  rig.Start();
  for (int i = 0; i < 5; ++i) rig.Step();
  const AgentState& s = rig.state();
  EXPECT_EQ(s.behaviour.mode, "go_to_goal");
  ASSERT_TRUE(s.path);
  EXPECT_TRUE(s.path->feasible);
  ASSERT_GE(s.path->knots.size(), 2u);
  EXPECT_LT((s.path->knots.front() - rig.pose.position()).norm(), 1e-9);
  EXPECT_LT((s.path->knots.back() - Vec2(60 * kIn, 540 * kIn)).norm(), 1e-9);
  EXPECT_EQ(s.planner_cycles, 5 * rig.config.planner.cycles_per_tick);
  EXPECT_GT(std::abs(s.wheels.left) + std::abs(s.wheels.right), 0.1);  // it drives
  // Telemetry lists every evader mode from the start.
  std::vector<std::string> names;
  for (const auto& [mode, seconds] : rig.fw->mode_times()) names.push_back(mode);
  EXPECT_EQ(names, (std::vector<std::string>{"go_to_goal", "flee", "evade", "random_walk"}));
}

TEST(Wiring, EvaderFleesWhenThePursuerIsCloserThanTheGoalThenEvades) {
  Rig rig(Role::kEvader);
  rig.config.behaviour.resume_after_s = 100.0;
  rig.world.other = Pose2{300 * kIn, 200 * kIn, DegToRad(90)};  // 100 in away, goal ~340 in
  rig.Start();
  rig.Step();
  EXPECT_EQ(rig.state().behaviour.mode, "flee");
  EXPECT_TRUE(rig.state().behaviour.flee);
  rig.world.other.reset();  // line of sight broken
  for (int i = 0; i < 10; ++i) rig.Step();
  EXPECT_EQ(rig.state().behaviour.mode, "evade");
  EXPECT_FALSE(rig.state().behaviour.flee);
  EXPECT_GT(rig.fw->mode_times()[1].second, 0.0);  // flee time accounted
}

TEST(Wiring, WithFleeOffTheEvaderNeverFlees) {
  Rig rig(Role::kEvader);
  rig.config.behaviour.flee = false;
  rig.world.other = Pose2{300 * kIn, 200 * kIn, DegToRad(90)};
  rig.Start();
  for (int i = 0; i < 10; ++i) rig.Step();
  EXPECT_EQ(rig.state().behaviour.mode, "evade");
  EXPECT_DOUBLE_EQ(rig.fw->mode_times()[1].second, 0.0);
}

TEST(Wiring, FleeFlagReachesThePlannersEvaluation) {
  AgentConfig c = fake::TestConfig(Role::kEvader, "E");
  c.planner.flee_weight = 3.5;
  PlannerTask task(c);
  AgentState s;
  s.belief = fake::EmptyWorld(c).grid;
  s.pose = Pose2{300 * kIn, 300 * kIn, 0.0};
  s.behaviour.goal = Vec2(60 * kIn, 540 * kIn);
  task.Run(s);
  EXPECT_DOUBLE_EQ(task.planner().evaluation().flee_weight(), 0.0);
  s.behaviour.flee = true;
  task.Run(s);
  EXPECT_DOUBLE_EQ(task.planner().evaluation().flee_weight(), 3.5);
  s.behaviour.flee = false;
  task.Run(s);
  EXPECT_DOUBLE_EQ(task.planner().evaluation().flee_weight(), 0.0);
}

TEST(Wiring, PlannerRetargetsWhenTheGoalMovesAndDropsThePathWithoutAGoal) {
  AgentConfig c = fake::TestConfig(Role::kPursuer, "P");
  PlannerTask task(c);
  AgentState s;
  s.belief = fake::EmptyWorld(c).grid;
  s.pose = Pose2{300 * kIn, 300 * kIn, 0.0};
  s.behaviour.goal = Vec2(500 * kIn, 500 * kIn);
  task.Run(s);
  ASSERT_TRUE(s.path);
  const std::int64_t cycles = s.planner_cycles;
  s.behaviour.goal = Vec2(100 * kIn, 500 * kIn);
  task.Run(s);
  ASSERT_TRUE(s.path);
  EXPECT_LT((s.path->knots.back() - *s.behaviour.goal).norm(), 1e-9);
  EXPECT_EQ(s.planner_cycles, cycles + c.planner.cycles_per_tick);  // kept, not rebuilt
  s.behaviour.goal.reset();
  task.Run(s);
  EXPECT_FALSE(s.path);
}

TEST(Wiring, PlannerSeesObstaclesMappingMarkedAfterItStarted) {
  AgentConfig c = fake::TestConfig(Role::kEvader, "E");
  c.planner.cycles_per_tick = 200;
  PlannerTask task(c);
  AgentState s;
  s.belief = fake::EmptyWorld(c).grid;
  s.pose = Pose2{300 * kIn, 100 * kIn, DegToRad(90)};
  s.behaviour.goal = Vec2(300 * kIn, 500 * kIn);
  task.Run(s);
  ASSERT_TRUE(s.path);
  ASSERT_EQ(s.path->knots.size(), 2u);  // straight up, nothing in the way
  // A wall across the straight line, known only now (as mapping would log it).
  for (int x = 200; x <= 400; ++x) {
    for (int y = 295; y <= 305; ++y) {
      s.belief.Set(x, y, Cell::kOccupied);
      s.occupied_log.push_back({x, y});
    }
  }
  for (int i = 0; i < 20; ++i) task.Run(s);
  ASSERT_TRUE(s.path);
  EXPECT_GT(s.path->knots.size(), 2u);  // it goes round the wall now
}

TEST(Wiring, PursuerPursuesWithPredictionAndRecordsIt) {
  Rig rig(Role::kPursuer);
  rig.Start();
  for (int i = 0; i < 30; ++i) {
    rig.world.other = Pose2{(200 + 1.5 * i) * kIn, 400 * kIn, 0.0};  // 30 in/s to the right
    rig.Step();
  }
  const AgentState& s = rig.state();
  EXPECT_EQ(s.behaviour.mode, "pursue");
  ASSERT_TRUE(s.behaviour.prediction);
  EXPECT_EQ(s.behaviour.prediction_pattern, "line");
  EXPECT_GT(s.behaviour.prediction->x(), 245 * kIn);  // ahead of the last sighting
  ASSERT_FALSE(s.predictions.empty());
  EXPECT_LE(s.predictions.size(), 30u);  // at most one per behaviour run
  const PredictionRecord& p = s.predictions.back();
  EXPECT_GT(p.target_t_s, p.t_s);
  ASSERT_TRUE(s.behaviour.goal);
}

TEST(Wiring, WithPredictionOffThePursuerGoesToTheLastSighting) {
  Rig rig(Role::kPursuer);
  rig.config.behaviour.prediction = false;
  rig.Start();
  Vec2 last;
  for (int i = 0; i < 30; ++i) {
    rig.world.other = Pose2{(200 + 1.5 * i) * kIn, 400 * kIn, 0.0};
    rig.Step();
    ASSERT_FALSE(rig.state().sightings.empty());
    last = rig.state().sightings.back().position;
  }
  EXPECT_EQ(rig.state().behaviour.mode, "pursue");
  ASSERT_TRUE(rig.state().behaviour.goal);
  EXPECT_LT((*rig.state().behaviour.goal - last).norm(), 1e-9);
  EXPECT_TRUE(rig.state().predictions.empty());
}

TEST(Wiring, WithSmartSeedingOffThePursuerExploresAfterLosingSight) {
  for (const bool smart : {true, false}) {
    Rig rig(Role::kPursuer);
    rig.config.behaviour.smart_seeding = smart;
    rig.Start();
    rig.world.other = Pose2{300 * kIn, 400 * kIn, 0.0};
    for (int i = 0; i < 5; ++i) rig.Step();
    rig.world.other.reset();
    for (int i = 0; i < 10; ++i) rig.Step();
    EXPECT_EQ(rig.state().behaviour.mode, smart ? "smart_seeding" : "explore");
  }
}

TEST(Wiring, NaivePursuerChasesTheSightingThenTheLastSighting) {
  Rig rig(Role::kPursuer);
  rig.config.behaviour.pursuer_kind = PursuerKind::kNaive;
  rig.Start();
  std::vector<std::string> names;
  for (const auto& [mode, seconds] : rig.fw->mode_times()) names.push_back(mode);
  EXPECT_EQ(names, (std::vector<std::string>{"explore", "last_sighting", "pursue", "random_walk"}));
  Vec2 last;
  for (int i = 0; i < 10; ++i) {
    rig.world.other = Pose2{(200 + 1.5 * i) * kIn, 400 * kIn, 0.0};
    rig.Step();
    last = rig.state().sightings.back().position;
  }
  EXPECT_EQ(rig.state().behaviour.mode, "pursue");
  ASSERT_TRUE(rig.state().behaviour.goal);
  EXPECT_LT((*rig.state().behaviour.goal - last).norm(), 1e-9);
  EXPECT_TRUE(rig.state().predictions.empty());
  rig.world.other.reset();
  for (int i = 0; i < 10; ++i) rig.Step();
  EXPECT_EQ(rig.state().behaviour.mode, "last_sighting");
  EXPECT_LT((*rig.state().behaviour.goal - last).norm(), 1e-9);
}

TEST(Wiring, SummaryHoldsModesPredictionsAndCounters) {
  Rig rig(Role::kPursuer);
  rig.Start();
  for (int i = 0; i < 20; ++i) {
    rig.world.other = Pose2{(200 + 1.5 * i) * kIn, 400 * kIn, 0.0};
    rig.Step();
  }
  rig.fw->Handle(fake::MakeFrame(rig.config, rig.world, rig.pose, rig.tick - 1));  // a resend
  const std::string dir = test::TempDir();
  const std::string file = dir + "/summary.json";
  WriteSummary(*rig.fw, file);
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["robot_id"], "P");
  EXPECT_EQ(j["role"], "pursuer");
  for (const char* mode : {"explore", "smart_seeding", "pursue", "random_walk"}) {
    EXPECT_TRUE(j["mode_time_s"].contains(mode)) << mode;
  }
  EXPECT_NEAR(j["mode_time_s"]["pursue"].get<double>(), 19 * 0.05, 1e-6);
  EXPECT_DOUBLE_EQ(j["first_sighting_s"].get<double>(), rig.state().first_sighting_s);
  ASSERT_EQ(j["predictions"].size(), rig.state().predictions.size());
  ASSERT_FALSE(j["predictions"].empty());
  for (const auto& p : j["predictions"]) {
    EXPECT_GE(p["target_t_s"].get<double>(), p["t_s"].get<double>());
    EXPECT_TRUE(p.contains("x_m") && p.contains("y_m"));
  }
  EXPECT_EQ(j["planner_cycles"].get<std::int64_t>(), rig.state().planner_cycles);
  EXPECT_GT(j["planner_cycles"].get<std::int64_t>(), 0);
  EXPECT_TRUE(j["max_turn_rate_jump_rps"].is_number());
  EXPECT_EQ(j["frames"]["accepted"], 20);
  EXPECT_EQ(j["frames"]["repeated"], 1);
  // Written through a temporary file: nothing else is left in the folder.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}

TEST(Wiring, SummaryOfAnAgentThatNeverSawAnyone) {
  Rig rig(Role::kEvader);
  rig.Start();
  rig.Step();
  const nlohmann::json j = nlohmann::json::parse(SummaryJson(*rig.fw));
  EXPECT_DOUBLE_EQ(j["first_sighting_s"].get<double>(), -1.0);
  EXPECT_TRUE(j["predictions"].empty());
}

TEST(Wiring, BehaviourSettingsAreSavedSoThatOverridesFindThem) {
  AgentConfig c = fake::TestConfig(Role::kEvader, "E");
  c.behaviour.prediction = false;
  c.behaviour.flee = false;
  c.planner.budget = PlannerBudget::kTime;
  const std::string yaml = AgentConfigToYaml(c);
  for (const char* key : {"prediction: false", "smart_seeding: true", "flee: false", "budget: time",
                          "flee_weight:", "turn_accel_rps2:"}) {
    EXPECT_NE(yaml.find(key), std::string::npos) << key;
  }
  const AgentConfig d = ParseAgentConfig(yaml, "c.yaml");
  EXPECT_EQ(AgentConfigToYaml(d), yaml);
  EXPECT_FALSE(d.behaviour.prediction);
  EXPECT_EQ(d.planner.budget, PlannerBudget::kTime);
}

TEST(Wiring, BadBehaviourAndBudgetFieldsAreNamed) {
  // Whole texts (not base + extra): GCC 12 warns falsely (-Wrestrict) on that concatenation.
  try {
    ParseAgentConfig(
        "robot: {id: E, role: evader}\ngoal: {x_m: 1, y_m: 1}\nplanner: {budget: fast}\n",
        "a.yaml");
    FAIL() << "accepted budget: fast";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a.yaml: planner.budget"), std::string::npos) << e.what();
  }
  try {
    ParseAgentConfig(
        "robot: {id: E, role: evader}\ngoal: {x_m: 1, y_m: 1}\nbehaviour: {prediction: maybe}\n",
        "b.yaml");
    FAIL() << "accepted prediction: maybe";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("b.yaml: behaviour.prediction"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pe::agent
