// The lockstep clock and the command checks, in process with a scripted bus (no LCM).

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <random>

#include "simulator/lockstep_clock.hpp"
#include "simulator/realtime_clock.hpp"
#include "tests/simulator/test_world.hpp"

namespace pe::sim {
namespace {

// A bus whose "agents" answer every published frame with the replies a script returns.
class ScriptedBus : public Bus {
 public:
  using Agent = std::function<std::vector<pe::motor_command_t>(int, const pe::sensor_frame_t&)>;
  explicit ScriptedBus(Agent agent) : agent_(std::move(agent)) {}

  void SetCommandHandler(CommandHandler h) override { handler_ = std::move(h); }
  void PublishFrame(int robot, const pe::sensor_frame_t& f) override {
    for (const auto& m : agent_(robot, f)) queue_.push_back({robot, m});
  }
  void PublishTruth(const pe::world_state_t& w) override {
    std::vector<char> buf(static_cast<std::size_t>(w.getEncodedSize()));
    w.encode(buf.data(), 0, static_cast<int>(buf.size()));
    truth.emplace_back(buf.begin(), buf.end());
  }
  void PublishEpisode(const pe::episode_status_t&) override {}
  void PublishProvenance(const pe::provenance_t&) override {}
  bool Poll(std::chrono::microseconds) override {
    while (!queue_.empty()) {
      const auto [robot, msg] = queue_.front();
      queue_.pop_front();
      if (handler_) handler_(robot, &msg);
    }
    return true;
  }

  std::vector<std::string> truth;

 private:
  Agent agent_;
  CommandHandler handler_;
  std::deque<std::pair<int, pe::motor_command_t>> queue_;
};

pe::motor_command_t Answer(const pe::sensor_frame_t& f, double left, double right) {
  pe::motor_command_t m;
  m.nonce = f.nonce;
  m.utime = f.utime;
  m.tick = f.tick;
  m.robot_id = f.robot_id;
  m.left = left;
  m.right = right;
  m.has_seed = false;
  m.seed = 0;
  return m;
}

Scenario ShortScenario() {
  Scenario s = test::TwoRobots({1.0, 1.0, 0.3}, {5.0, 5.0, 2.0});
  s.time_limit_s = 0.5;  // 10 ticks
  return s;
}

TEST(LockstepClock, RejectsWrongNonceTickAndNaNAndClampsOutOfRange) {
  const OccupancyGrid grid = test::FreeGrid();
  const Scenario s = ShortScenario();
  Simulation sim(s, grid, 99);
  ScriptedBus bus([](int, const pe::sensor_frame_t& f) {
    pe::motor_command_t other = Answer(f, 1, 1);
    other.nonce = f.nonce + 1;
    pe::motor_command_t future = Answer(f, 1, 1);
    future.tick = f.tick + 5;
    return std::vector<pe::motor_command_t>{other, Answer(f, std::nan(""), 1), future,
                                            Answer(f, 1, std::numeric_limits<double>::infinity()),
                                            Answer(f, 2.0, 0.5)};
  });
  Link link(bus, 99, {}, 1);
  RunLockstep(sim, link, {});
  EXPECT_EQ(sim.state().outcome, Outcome::kTimeout);
  EXPECT_EQ(sim.tick(), 10);
  EXPECT_EQ(link.counters().commands_rejected, 4 * 2 * 10);
  EXPECT_EQ(link.counters().commands_received, 2 * 10);
  EXPECT_EQ(link.counters().commands_clamped, 2 * 10);
  EXPECT_DOUBLE_EQ(sim.world().robot(0).wheels.left_mps, s.robots[0].max_wheel_speed_mps);
  EXPECT_DOUBLE_EQ(sim.world().robot(0).wheels.right_mps, 0.5 * s.robots[0].max_wheel_speed_mps);
  EXPECT_EQ(bus.truth.size(), 10u);
}

TEST(LockstepClock, LostAnswersAreResentAndTruthIsUnchanged) {
  const OccupancyGrid grid = test::FreeGrid();
  const Scenario s = ShortScenario();
  const auto policy = [](const pe::sensor_frame_t& f) {
    return Answer(f, 0.5 + 0.05 * static_cast<double>(f.tick % 7), 0.8);
  };
  const auto run = [&](double loss, std::int64_t* resent) {
    Simulation sim(s, grid, 5);
    std::mt19937_64 rng(3);
    ScriptedBus bus([&](int, const pe::sensor_frame_t& f) {
      if (std::uniform_real_distribution<double>(0, 1)(rng) < loss) {
        return std::vector<pe::motor_command_t>{};
      }
      return std::vector<pe::motor_command_t>{policy(f)};
    });
    Link link(bus, 5, {}, 1);
    LockstepSettings settings;
    settings.resend_s = 0.0001;
    RunLockstep(sim, link, settings);
    *resent = link.counters().frames_resent;
    return bus.truth;
  };
  std::int64_t resent_clean = 0;
  std::int64_t resent_lossy = 0;
  const auto clean = run(0.0, &resent_clean);
  const auto lossy = run(0.4, &resent_lossy);
  EXPECT_EQ(resent_clean, 0);
  EXPECT_GT(resent_lossy, 0);
  ASSERT_EQ(clean.size(), 10u);
  EXPECT_EQ(lossy, clean);
}

TEST(LockstepClock, SilentRobotAbortsNamingIt) {
  const OccupancyGrid grid = test::FreeGrid();
  const Scenario s = ShortScenario();
  Simulation sim(s, grid, 5);
  ScriptedBus bus([](int robot, const pe::sensor_frame_t& f) {
    if (robot == 1 && f.tick >= 3) return std::vector<pe::motor_command_t>{};
    return std::vector<pe::motor_command_t>{Answer(f, 0, 0)};
  });
  Link link(bus, 5, {}, 1);
  LockstepSettings settings;
  settings.silence_timeout_s = 0.05;
  RunLockstep(sim, link, settings);
  EXPECT_EQ(sim.state().outcome, Outcome::kAborted);
  EXPECT_NE(sim.state().reason.find("E1"), std::string::npos) << sim.state().reason;
  EXPECT_EQ(sim.state().reason.find("P1"), std::string::npos) << sim.state().reason;
  EXPECT_EQ(sim.tick(), 3);
}

// Real time: an agent that answers frames 10 ticks (0.5 s) old steers from where its robot was.
// Its commands arrive every tick, but the watchdog (0.25 s) keys on the age of the tick a command
// answers, so that robot stands still as a silent one does; the robot answered at once drives.
TEST(RealtimeClock, CommandsAnsweringOldFramesAreNotApplied) {
  const OccupancyGrid grid = test::FreeGrid();
  Scenario s = ShortScenario();
  s.time_limit_s = 1.0;
  Simulation sim(s, grid, 5);
  std::vector<pe::sensor_frame_t> history;  // robot 0's frames
  ScriptedBus bus([&](int robot, const pe::sensor_frame_t& f) {
    if (robot == 1) return std::vector<pe::motor_command_t>{Answer(f, 1, 1)};
    history.push_back(f);
    if (history.size() <= 10) return std::vector<pe::motor_command_t>{};
    return std::vector<pe::motor_command_t>{Answer(history[history.size() - 11], 1, 1)};
  });
  Link link(bus, 5, {}, 1);
  const Pose2 start0 = sim.world().robot(0).pose;
  const Pose2 start1 = sim.world().robot(1).pose;
  RealtimeSettings settings;
  settings.speed = 20.0;  // 1 s simulated in 0.05 s
  RunRealtime(sim, link, settings);
  ASSERT_EQ(sim.state().outcome, Outcome::kTimeout);
  const auto moved = [&](int r, const Pose2& from) {
    const Pose2& p = sim.world().robot(r).pose;
    return std::hypot(p.x - from.x, p.y - from.y);
  };
  EXPECT_GT(link.counters().commands_received, 20);  // robot 0's late answers did arrive
  EXPECT_LT(moved(0, start0), 1e-9);
  EXPECT_GT(moved(1, start1), 0.3);
}

// Real time: robot 0's agent answers for 0.5 s of simulated time and then dies; robot 1's answers
// throughout. With the default agent timeout (2 s) EPISODE names robot 0 and the episode runs on;
// with --abort-on-silent-agent it ends as aborted, naming robot 0 only, about 2 s after the last
// answer.
struct DeadAgentRun {
  Outcome outcome;
  std::string reason;
  std::vector<std::string> running_reasons;  // EPISODE's reasons while running
  double elapsed_s;
};

DeadAgentRun RunWithADeadAgent(bool abort_on_silent) {
  const OccupancyGrid grid = test::FreeGrid();
  Scenario s = ShortScenario();
  s.time_limit_s = 4.0;
  Simulation sim(s, grid, 5);
  class Recording : public ScriptedBus {
   public:
    using ScriptedBus::ScriptedBus;
    void PublishEpisode(const pe::episode_status_t& m) override { reasons.push_back(m.reason); }
    std::vector<std::string> reasons;
  } bus([&](int robot, const pe::sensor_frame_t& f) {
    if (robot == 0 && f.tick >= 10) return std::vector<pe::motor_command_t>{};
    return std::vector<pe::motor_command_t>{Answer(f, 0.2, 0.2)};
  });
  Link link(bus, 5, {}, 1);
  RealtimeSettings settings;
  settings.speed = 40.0;
  settings.abort_on_silent_agent = abort_on_silent;
  RunRealtime(sim, link, settings);
  return {sim.state().outcome, sim.state().reason, bus.reasons, sim.elapsed_s()};
}

TEST(RealtimeClock, ADeadAgentIsNamedInEpisodeAndCanAbortIt) {
  const std::string id0 = ShortScenario().robots[0].id;
  const std::string id1 = ShortScenario().robots[1].id;
  const DeadAgentRun reported = RunWithADeadAgent(false);
  EXPECT_EQ(reported.outcome, Outcome::kTimeout);
  ASSERT_FALSE(reported.running_reasons.empty());
  EXPECT_EQ(reported.running_reasons.front(), "") << "alive at 1 s";
  EXPECT_NE(reported.running_reasons.back().find("robot " + id0 + " silent"), std::string::npos)
      << reported.running_reasons.back();
  EXPECT_EQ(reported.running_reasons.back().find("robot " + id1), std::string::npos);

  const DeadAgentRun aborted = RunWithADeadAgent(true);
  EXPECT_EQ(aborted.outcome, Outcome::kAborted);
  EXPECT_NE(aborted.reason.find("robot " + id0 + " silent"), std::string::npos) << aborted.reason;
  EXPECT_EQ(aborted.reason.find("robot " + id1), std::string::npos) << aborted.reason;
  // Last answer at tick 9 (0.45 s); dead once it is more than 2 s old.
  EXPECT_NEAR(aborted.elapsed_s, 0.45 + 2.0, 0.1);
}

TEST(RealtimeClock, SilentAgentsNamesEachDeadOneAndOneThatNeverAnswered) {
  const OccupancyGrid grid = test::FreeGrid();
  Scenario s = ShortScenario();
  s.time_limit_s = 10.0;
  Simulation sim(s, grid, 5);
  for (int k = 0; k < 50; ++k) sim.Step(std::vector<WheelCommand>(2));  // 2.5 s
  const std::string id0 = s.robots[0].id, id1 = s.robots[1].id;
  EXPECT_EQ(SilentAgents(sim, {45, 49}, 2.0), "");
  EXPECT_EQ(SilentAgents(sim, {-1, 49}, 2.0),
            "robot " + id0 + " silent for 2.55 s (no command yet)");
  const std::string both = SilentAgents(sim, {-1, 5}, 2.0);
  EXPECT_NE(both.find("robot " + id1 + " silent for 2.25 s (newest command answers tick 5)"),
            std::string::npos)
      << both;
  EXPECT_NE(both.find("; "), std::string::npos) << both;
}

}  // namespace
}  // namespace pe::sim
