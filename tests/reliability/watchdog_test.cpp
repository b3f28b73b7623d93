// Watchdogs, measured: in real time the simulator stops a robot whose commands stop within
// 250 ms of simulated time (the existing simulator test allows 650 ms); the agent commands zero
// once its frames stop for frame_timeout_s (not before), and answers again when they return.

#include <gtest/gtest.h>

#include <fstream>
#include <pe/motor_command_t.hpp>
#include <pe/world_state_t.hpp>
#include <sstream>

#include "tests/reliability/rel_support.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

// Answers P1's frames with full speed ahead up to tick `last_tick`, then goes silent.
class ShortLivedAgent {
 public:
  ShortLivedAgent(const std::string& url, std::int64_t last_tick)
      : last_tick_(last_tick), lcm_(url) {
    lcm_.subscribeFunction(
        "SENSORS_P1",
        +[](const lcm::ReceiveBuffer* rb, const std::string&, ShortLivedAgent* self) {
          self->On(rb);
        },
        this);
    thread_ = std::thread([this] {
      while (!stop_) lcm_.handleTimeout(5);
    });
  }
  ~ShortLivedAgent() {
    stop_ = true;
    thread_.join();
  }
  std::int64_t last_answered_utime() const { return last_utime_; }

 private:
  void On(const lcm::ReceiveBuffer* rb) {
    pe::sensor_frame_t f;
    if (f.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0 || f.tick > last_tick_) return;
    pe::motor_command_t m;
    m.nonce = f.nonce;
    m.utime = f.utime;
    m.tick = f.tick;
    m.robot_id = "P1";
    m.left = m.right = 0.8;
    m.has_seed = false;  // scripted: no seed to check
    m.seed = 0;
    lcm_.publish("MOTOR_P1", &m);
    last_utime_ = std::max<std::int64_t>(last_utime_, f.utime);
  }
  const std::int64_t last_tick_;
  lcm::LCM lcm_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::atomic<std::int64_t> last_utime_{-1};
};

TEST(Watchdog, SimulatorStopsARobotWithin250msOfSimulatedTimeAfterItsLastCommand) {
  const std::string url = UniqueLcmUrl();
  RawListener truth(url, "TRUTH");
  ShortLivedAgent agent(url, 30);
  Process sim({BinPath("pe_sim"), ShortOpenScenario(3.0), "--mode", "realtime", "--speed", "2",
               "--lcm-url", url, "--quiet", "--monitor", "--watchdog-s", "0.25"});
  const auto code = sim.Wait(30s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << sim.Stderr();
  std::this_thread::sleep_for(50ms);
  const std::int64_t last_cmd_us = agent.last_answered_utime();
  ASSERT_GT(last_cmd_us, 0);
  std::int64_t moving_until_us = -1, first_stopped_us = -1;
  for (const auto& w : truth.Decoded<pe::world_state_t>("TRUTH")) {
    const bool moving = w.robots[0].left_mps != 0.0 || w.robots[0].right_mps != 0.0;
    if (w.utime > last_cmd_us && moving) moving_until_us = w.utime;
    if (w.utime > last_cmd_us && !moving && first_stopped_us < 0) first_stopped_us = w.utime;
    // The last command drives the robot for at most 250 ms of simulated time (the state
    // stamped utime is the end of a step): anything later stands still.
    if (w.utime > last_cmd_us + 250000) {
      EXPECT_FALSE(moving) << "still moving " << (w.utime - last_cmd_us) / 1000
                           << " ms of simulated time after its last command";
    }
  }
  ASSERT_GT(first_stopped_us, 0) << "the robot never stopped";
  EXPECT_LE(first_stopped_us - last_cmd_us, 300000);
  // It does keep the last command until the watchdog fires (no stop on a single late packet).
  EXPECT_GE(moving_until_us - last_cmd_us, 150000) << "stopped too early";
  std::cerr << "[ FIGURE ] simulator watchdog: stopped " << (first_stopped_us - last_cmd_us) / 1000
            << " ms of simulated time after the last command\n";
}

TEST(Watchdog, AgentCommandsZeroWhenFramesStopAndAnswersAgainWhenTheyReturn) {
  // The stop on silence is the real-time (robot) setting; configurations for lockstep turn it off.
  const AgentConfigs cfg = WriteConfigs(
      ArenaScenario(), "4", {"watchdog.frame_timeout_s=0.3", "watchdog.stop_on_silence=true"});
  const std::string url = UniqueLcmUrl();
  RawListener out(url, "MOTOR_E1");
  Process evader(AgentArgv("evader", "E1", cfg.evader_yaml, url));
  lcm::LCM lcm(url);
  ASSERT_TRUE(lcm.good());
  const auto answers = [&] { return out.Count("MOTOR_E1"); };
  ASSERT_TRUE(WaitUntil(
      [&] {
        const pe::sensor_frame_t f = HandFrame(0, 7);
        lcm.publish("SENSORS_E1", &f);
        std::this_thread::sleep_for(20ms);
        return answers() > 0;
      },
      20s))
      << evader.Stderr();
  std::int64_t tick = 1;
  const auto step = [&] {
    const std::size_t before = answers();
    const pe::sensor_frame_t f = HandFrame(tick++, 7);
    lcm.publish("SENSORS_E1", &f);
    return WaitUntil([&] { return answers() > before; }, 3s);
  };
  for (int i = 0; i < 20; ++i) ASSERT_TRUE(step());
  const auto moving = out.Decoded<pe::motor_command_t>("MOTOR_E1").back();
  ASSERT_NE(moving.left + moving.right, 0.0) << "the evader should be driving to its goal";

  // Frames stop.
  const auto silent_from = std::chrono::steady_clock::now();
  const std::size_t before = answers();
  ASSERT_TRUE(WaitUntil([&] { return answers() > before; }, 3s)) << "no stop command";
  const auto stop_after = std::chrono::steady_clock::now() - silent_from;
  const auto stop = out.Decoded<pe::motor_command_t>("MOTOR_E1")[before];
  EXPECT_EQ(stop.left, 0.0);
  EXPECT_EQ(stop.right, 0.0);
  EXPECT_GE(stop_after, 250ms) << "stopped before frame_timeout_s";
  EXPECT_LT(stop_after, 1500ms);
  std::cerr << "[ FIGURE ] agent watchdog: zero command "
            << std::chrono::duration_cast<std::chrono::milliseconds>(stop_after).count()
            << " ms after the last frame (frame_timeout_s 0.3)\n";

  // Frames return: the agent answers the next tick, driving again.
  ASSERT_TRUE(step()) << "no answer after the frames returned";
  const auto resumed = out.Decoded<pe::motor_command_t>("MOTOR_E1").back();
  EXPECT_EQ(resumed.tick, tick - 1);
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(step());
  const auto later = out.Decoded<pe::motor_command_t>("MOTOR_E1").back();
  EXPECT_NE(later.left + later.right, 0.0) << "the agent did not drive again";
  EXPECT_EQ(evader.Stop(3000ms), 0);
}

}  // namespace
}  // namespace pe::test
