// Drives the real pe_agent binary over LCM with hand-made sensor frames (no simulator).

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>
#include <pe/agent_telemetry_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/sensor_frame_t.hpp>

#include "agent/config.hpp"
#include "test_world.hpp"
#include "tests/support/process.hpp"

namespace pe::agent {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

pe::sensor_frame_t ToMessage(const SensorFrame& f) {
  pe::sensor_frame_t m;
  m.nonce = f.nonce;
  m.utime = f.utime_us;
  m.tick = f.tick;
  m.robot_id = f.robot_id;
  m.x = f.pose.x;
  m.y = f.pose.y;
  m.theta = f.pose.theta;
  for (int i = 0; i < 3; ++i) {
    m.range_angle[i] = f.ranges[i].angle_rad;
    m.range_distance[i] = f.ranges[i].distance_m;
    m.range_max[i] = f.ranges[i].max_m;
  }
  m.num_rays = static_cast<int16_t>(f.rays.size());
  for (const VisionRay& r : f.rays) {
    m.ray_angle.push_back(static_cast<float>(r.angle_rad));
    m.ray_distance.push_back(static_cast<float>(r.distance_m));
    m.ray_hit.push_back(static_cast<int8_t>(r.hit));
    m.ray_class.push_back(static_cast<int8_t>(r.robot_class));
    m.ray_robot.push_back(static_cast<int16_t>(r.robot_index));
  }
  m.num_robot_ids = static_cast<int16_t>(f.robot_ids.size());
  m.robot_ids = f.robot_ids;
  m.vision_range = f.vision_range_m;
  return m;
}

class Listener {
 public:
  void OnMotor(const lcm::ReceiveBuffer*, const std::string&, const pe::motor_command_t* m) {
    motors.push_back(*m);
  }
  void OnTelemetry(const lcm::ReceiveBuffer*, const std::string&, const pe::agent_telemetry_t* m) {
    telemetry.push_back(*m);
  }
  std::vector<pe::motor_command_t> motors;
  std::vector<pe::agent_telemetry_t> telemetry;
};

class AgentProcess : public ::testing::Test {
 protected:
  void SetUp() override {
    url_ = test::UniqueLcmUrl();
    config_ = fake::TestConfig(Role::kEvader, "evader");
    config_.watchdog.frame_timeout_s = 0.3;
    config_.watchdog.startup_timeout_s = 20.0;
    config_file_ = test::TempDir() + "/evader.yaml";
    SaveAgentConfig(config_, config_file_);
    lcm_ = std::make_unique<lcm::LCM>(url_);
    ASSERT_TRUE(lcm_->good());
    lcm_->subscribe("MOTOR_evader", &Listener::OnMotor, &listener_);
    lcm_->subscribe("TELEMETRY_evader", &Listener::OnTelemetry, &listener_);
    world_ = fake::EmptyWorld(config_);
  }

  void Send(std::int64_t tick, std::int64_t nonce = 1234) {
    const Pose2 pose{500 * kMetresPerInch, (60 + tick) * kMetresPerInch, DegToRad(150)};
    const pe::sensor_frame_t m = ToMessage(fake::MakeFrame(config_, world_, pose, tick, nonce));
    lcm_->publish("SENSORS_evader", &m);
  }

  // Handles messages until `done` or the deadline; returns done().
  bool PumpUntil(const std::function<bool()>& done, std::chrono::milliseconds limit) {
    const auto deadline = Clock::now() + limit;
    while (!done() && Clock::now() < deadline) lcm_->handleTimeout(10);
    return done();
  }

  // The start-up handshake: tick 0 again and again until the agent (still starting) answers.
  bool Handshake() {
    for (int i = 0; i < 100; ++i) {
      Send(0);
      if (PumpUntil([&] { return !listener_.motors.empty(); }, 100ms)) return true;
    }
    return false;
  }

  std::optional<pe::motor_command_t> AnswerFor(std::int64_t tick) {
    const std::size_t seen = listener_.motors.size();
    Send(tick);
    if (!PumpUntil([&] { return listener_.motors.size() > seen; }, 2000ms)) return std::nullopt;
    return listener_.motors.back();
  }

  std::string url_;
  AgentConfig config_;
  std::string config_file_;
  std::unique_ptr<lcm::LCM> lcm_;
  Listener listener_;
  fake::TestWorld world_;
};

TEST_F(AgentProcess, AnswersFramesResendsAndStopsWhenFramesStop) {
  test::Process agent({test::BinPath("pe_agent"), "--role", "evader", "--id", "evader", "--config",
                       config_file_, "--lcm-url", url_});
  ASSERT_TRUE(Handshake()) << agent.Stderr();
  EXPECT_EQ(listener_.motors.back().tick, 0);
  EXPECT_EQ(listener_.motors.back().nonce, 1234);

  std::optional<pe::motor_command_t> last;
  for (int tick = 1; tick <= 20; ++tick) {
    last = AnswerFor(tick);
    ASSERT_TRUE(last) << "no answer for tick " << tick;
    EXPECT_EQ(last->tick, tick);
    EXPECT_EQ(last->nonce, 1234);
    EXPECT_EQ(last->robot_id, "evader");
    EXPECT_LE(std::abs(last->left), 1.0);
  }
  EXPECT_NE(last->left + last->right, 0.0);  // heading for its goal

  const std::optional<pe::motor_command_t> again = AnswerFor(20);  // a resend
  ASSERT_TRUE(again);
  EXPECT_EQ(again->tick, 20);
  EXPECT_EQ(again->left, last->left);
  EXPECT_EQ(again->right, last->right);
  EXPECT_EQ(again->utime, last->utime);

  // Frames stop: within the 0.3 s frame timeout (plus slack) the agent commands zero.
  const std::size_t seen = listener_.motors.size();
  ASSERT_TRUE(PumpUntil([&] { return listener_.motors.size() > seen; }, 3000ms));
  const pe::motor_command_t& stop = listener_.motors[seen];
  EXPECT_EQ(stop.left, 0.0);
  EXPECT_EQ(stop.right, 0.0);
  EXPECT_EQ(stop.nonce, 1234);

  // Frames return: the agent answers again.
  const std::optional<pe::motor_command_t> resumed = AnswerFor(21);
  ASSERT_TRUE(resumed);
  EXPECT_EQ(resumed->tick, 21);

  // A foreign episode's frame gets no answer.
  const std::size_t before_foreign = listener_.motors.size();
  Send(22, 999);
  PumpUntil([] { return false; }, 200ms);
  EXPECT_EQ(listener_.motors.size(), before_foreign);

  EXPECT_EQ(agent.Stop(3000ms), 0) << agent.Stderr();
  EXPECT_NE(agent.Stderr().find("foreign"), std::string::npos);
  // The SIGTERM left a zero command behind.
  PumpUntil([] { return false; }, 100ms);
  ASSERT_FALSE(listener_.motors.empty());
  EXPECT_EQ(listener_.motors.back().left, 0.0);
}

// With watchdog.stop_on_silence off (what the launcher writes for lockstep) frames that stop get
// no zero command: a stop answers the last tick, and a lockstep simulator still waiting for that
// tick's lost answer would take it for the answer.
TEST_F(AgentProcess, NoStopOnSilenceWhenTurnedOff) {
  config_.watchdog.stop_on_silence = false;
  SaveAgentConfig(config_, config_file_);
  test::Process agent({test::BinPath("pe_agent"), "--role", "evader", "--id", "evader", "--config",
                       config_file_, "--lcm-url", url_});
  ASSERT_TRUE(Handshake()) << agent.Stderr();
  for (int tick = 1; tick <= 5; ++tick) ASSERT_TRUE(AnswerFor(tick)) << "tick " << tick;
  // Frames stop for three frame timeouts: nothing is published.
  const std::size_t seen = listener_.motors.size();
  PumpUntil([] { return false; }, 1000ms);
  EXPECT_EQ(listener_.motors.size(), seen);
  EXPECT_NE(agent.Stderr().find("no sensor frames"), std::string::npos) << agent.Stderr();
  EXPECT_TRUE(AnswerFor(6)) << "frames return: it answers again";
  EXPECT_EQ(agent.Stop(3000ms), 0) << agent.Stderr();
}

TEST_F(AgentProcess, PublishesTelemetryWithCounters) {
  test::Process agent({test::BinPath("pe_agent"), "--role", "evader", "--id", "evader", "--config",
                       config_file_, "--lcm-url", url_, "--quiet", "--monitor"});
  ASSERT_TRUE(Handshake()) << agent.Stderr();
  for (int tick = 1; tick <= 10; ++tick) ASSERT_TRUE(AnswerFor(tick));
  Send(5);  // stale
  for (int tick = 11; tick <= 13; ++tick) ASSERT_TRUE(AnswerFor(tick));
  // Telemetry at 5 Hz of sensor time: ticks 0, 4, 8, 12.
  ASSERT_TRUE(PumpUntil([&] { return listener_.telemetry.size() >= 4; }, 2000ms));
  const pe::agent_telemetry_t& t = listener_.telemetry.back();
  EXPECT_EQ(t.tick, 12);
  EXPECT_EQ(t.robot_id, "evader");
  EXPECT_EQ(t.mode, "go_to_goal");
  EXPECT_EQ(t.frames_stale, 1);
  EXPECT_EQ(t.frames_accepted, 13);
  EXPECT_EQ(t.num_tasks, static_cast<int16_t>(t.task_names.size()));
  EXPECT_EQ(agent.Stop(3000ms), 0);
}

// Without --monitor nothing but MOTOR_<ID> is published: the telemetry that ticks 0, 4 and 8
// would carry is not sent.
TEST_F(AgentProcess, PublishesNoTelemetryWithoutMonitor) {
  test::Process agent({test::BinPath("pe_agent"), "--role", "evader", "--id", "evader", "--config",
                       config_file_, "--lcm-url", url_, "--quiet"});
  ASSERT_TRUE(Handshake()) << agent.Stderr();
  for (int tick = 1; tick <= 10; ++tick) ASSERT_TRUE(AnswerFor(tick));
  PumpUntil([] { return false; }, 200ms);  // what was sent has arrived
  EXPECT_TRUE(listener_.telemetry.empty()) << listener_.telemetry.size() << " telemetry messages";
  EXPECT_EQ(agent.Stop(3000ms), 0) << agent.Stderr();
}

// Real time, an agent slower than a tick: frames queue up while it deliberates. It answers the
// newest and counts the others as superseded, instead of answering older and older frames.
TEST_F(AgentProcess, ASlowAgentAnswersTheNewestFrameAndCountsTheOthers) {
  const std::string summary = test::TempDir() + "/summary.json";
  test::Process agent({test::BinPath("pe_agent"), "--role", "evader", "--id", "evader", "--config",
                       config_file_, "--lcm-url", url_, "--summary-out", summary,
                       "--test-deliberate-delay-ms", "800"});
  ASSERT_TRUE(Handshake()) << agent.Stderr();
  // The agent now deliberates on tick 0 for 0.8 s; ticks 1-10 arrive meanwhile.
  const std::size_t seen = listener_.motors.size();
  for (int tick = 1; tick <= 10; ++tick) Send(tick);
  ASSERT_TRUE(PumpUntil(
      [&] { return !listener_.motors.empty() && listener_.motors.back().tick == 10; }, 3000ms))
      << "no answer for the newest frame within 3 s (answering them in order takes 8 s)\n"
      << agent.Stderr();
  int older = 0;
  for (std::size_t i = seen; i < listener_.motors.size(); ++i) {
    older += listener_.motors[i].tick >= 1 && listener_.motors[i].tick <= 9;
  }
  EXPECT_LE(older, 1) << "frames 1-9 answered one by one";
  EXPECT_EQ(agent.Stop(5000ms), 0) << agent.Stderr();
  std::ifstream in(summary);
  ASSERT_TRUE(in) << summary;
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_GE(j["frames"]["superseded"].get<int>(), 8) << j["frames"].dump();
  EXPECT_NE(agent.Stderr().find("superseded"), std::string::npos) << agent.Stderr();
}

// Real time at 20 Hz (a frame every 50 ms of wall time), an agent whose every deliberation takes
// 60 ms: it steers from fresh frames (answered in order, it would fall a tick further behind
// every 5 ticks, 7 behind by the 40th; the bound leaves 2 ticks for a loaded machine), its planner
// runs at least once every few ticks, and the planner runs it passed over are counted as skipped.
TEST_F(AgentProcess, ASlowedAgentSteersFromFreshFramesAndPlansEveryFewTicksCountingTheSkipped) {
  const std::string summary = test::TempDir() + "/summary.json";
  test::Process agent({test::BinPath("pe_agent"), "--role", "evader", "--id", "evader", "--config",
                       config_file_, "--lcm-url", url_, "--summary-out", summary, "--quiet",
                       "--test-deliberate-delay-ms", "60"});
  ASSERT_TRUE(Handshake()) << agent.Stderr();
  constexpr int kTicks = 40;
  std::size_t seen = listener_.motors.size();
  int max_age = 0, answers = 0;
  auto next = Clock::now();
  for (int tick = 1; tick <= kTicks; ++tick) {
    Send(tick);
    next += 50ms;
    PumpUntil([&] { return Clock::now() >= next; }, 60ms);
    // Each answer's age: the newest frame sent before it arrived, less the frame it answers.
    for (; seen < listener_.motors.size(); ++seen, ++answers) {
      max_age = std::max(max_age, tick - static_cast<int>(listener_.motors[seen].tick));
    }
  }
  EXPECT_GE(answers, kTicks / 4) << agent.Stderr();
  EXPECT_LE(max_age, 4) << "steered from a frame more than four ticks old: a backlog";
  EXPECT_EQ(agent.Stop(5000ms), 0) << agent.Stderr();
  std::ifstream in(summary);
  ASSERT_TRUE(in) << summary;
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json* planner = nullptr;
  for (const nlohmann::json& t : j["tasks"]) {
    if (t["name"] == "planner") planner = &t;
  }
  ASSERT_NE(planner, nullptr) << j["tasks"].dump();
  // Every 5 ticks on a quiet machine; 8 leaves room for load (0.35 s seen at load 15), and a
  // planner that stopped running would show the whole 2 s.
  EXPECT_LE((*planner)["max_gap_s"].get<double>(), 8 * 0.05 + 1e-9) << planner->dump();
  // A run every 50 ms was due; at one frame per 60 ms about one in six was passed over, and
  // every due run either ran or is counted as skipped.
  EXPECT_GE((*planner)["skipped"].get<int>(), kTicks / 10) << planner->dump();
  EXPECT_GE((*planner)["runs"].get<int>() + (*planner)["skipped"].get<int>(), kTicks - 2)
      << planner->dump();
}

TEST(AgentCommandLine, BadInputExitsWithTwoAndNamesIt) {
  const std::string dir = test::TempDir();
  AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  SaveAgentConfig(c, dir + "/e.yaml");
  const std::string bin = test::BinPath("pe_agent");
  test::RunResult r =
      test::Run({bin, "--role", "pursuer", "--id", "evader", "--config", dir + "/e.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--role pursuer does not match"), std::string::npos) << r.err;
  r = test::Run({bin, "--role", "evader", "--id", "e2", "--config", dir + "/e.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--id e2 does not match"), std::string::npos) << r.err;
  r = test::Run({bin, "--role", "evader", "--id", "evader", "--config", dir + "/e.yaml", "--policy",
                 "zigzag"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--policy"), std::string::npos) << r.err;
  r = test::Run({bin, "--role", "evader", "--id", "evader", "--config", dir + "/none.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.yaml: file not found"), std::string::npos) << r.err;
  r = test::Run(
      {bin, "--role", "evader", "--id", "evader", "--config", dir + "/e.yaml", "--frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

// --print-config: every setting as the agent would run with it, defaults filled in, as YAML that
// loads back to the same configuration; a configuration that gives only some settings gets the
// rest from the defaults.
TEST(AgentCommandLine, PrintConfigShowsEverySettingAndLoadsBack) {
  const std::string dir = test::TempDir();
  std::ofstream(dir + "/short.yaml") << "robot: {id: E1, role: evader}\n"
                                        "goal: {x_m: 1.0, y_m: 2.0}\n"
                                        "planner: {population: 12}\n";
  const test::RunResult r =
      test::Run({test::BinPath("pe_agent"), "--config", dir + "/short.yaml", "--print-config"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const AgentConfig printed = ParseAgentConfig(r.out, "printed");
  EXPECT_EQ(printed.planner.settings.population, 12);
  EXPECT_EQ(printed.planner.settings.clearance_margin_m,
            AgentConfig{}.planner.settings.clearance_margin_m);
  EXPECT_EQ(AgentConfigToYaml(printed), r.out) << "the printed configuration does not load back";
  for (const char* section : {"robot:", "sensors:", "world:", "goal:", "timing:", "planner:",
                              "control:", "behaviour:", "watchdog:"}) {
    EXPECT_NE(("\n" + r.out).find(std::string("\n") + section), std::string::npos)
        << section << r.out;
  }
  const test::RunResult bad =
      test::Run({test::BinPath("pe_agent"), "--config", dir + "/short.yaml"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--role is required"), std::string::npos) << bad.err;
}

TEST(AgentCommandLine, ExitsAfterTheStartupTimeoutWithoutFrames) {
  const std::string dir = test::TempDir();
  AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  c.watchdog.startup_timeout_s = 0.3;
  SaveAgentConfig(c, dir + "/p.yaml");
  const test::RunResult r =
      test::Run({test::BinPath("pe_agent"), "--role", "pursuer", "--id", "pursuer", "--config",
                 dir + "/p.yaml", "--lcm-url", test::UniqueLcmUrl()},
                std::chrono::seconds(10));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.err.find("startup_timeout_s"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pe::agent
