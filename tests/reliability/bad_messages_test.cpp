// Bad messages on a running bus: truncated payloads, another type's fingerprint on a known
// channel, out-of-order and duplicated ticks, NaN, infinite and huge values, sent to a running
// pe_sim (MOTOR_<id>) and a running pe_agent (SENSORS_<id>). They are rejected or clamped,
// counted (pe_sim's JSON line and EPISODE; the agent's TELEMETRY), and the episode still ends
// normally.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <pe/agent_telemetry_t.hpp>
#include <pe/episode_status_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/sensor_frame_t.hpp>

#include "tests/reliability/rel_support.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename T>
std::string Encode(const T& m) {
  std::string buf(static_cast<std::size_t>(m.getEncodedSize()), '\0');
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

// Hears every new sensor frame of one robot and answers it with junk on both of its channels.
class Sprayer {
 public:
  Sprayer(const std::string& url, std::string id) : id_(std::move(id)), lcm_(url) {
    lcm_.subscribeFunction(
        "SENSORS_" + id_,
        +[](const lcm::ReceiveBuffer* rb, const std::string&, Sprayer* self) { self->On(rb); },
        this);
    thread_ = std::thread([this] {
      while (!stop_) lcm_.handleTimeout(10);
    });
  }
  ~Sprayer() {
    stop_ = true;
    thread_.join();
  }
  int sent() const { return sent_; }

 private:
  void Publish(const std::string& channel, const std::string& bytes) {
    lcm_.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
    ++sent_;
  }
  void On(const lcm::ReceiveBuffer* rb) {
    pe::sensor_frame_t f;
    if (f.decode(rb->data, 0, static_cast<int>(rb->data_size)) < 0) return;  // our own junk
    if (f.tick <= last_tick_) return;  // only new ticks from the simulator
    last_tick_ = f.tick;
    const std::string motor = "MOTOR_" + id_, sensors = "SENSORS_" + id_;
    pe::motor_command_t c;
    c.nonce = f.nonce;
    c.utime = f.utime;
    c.tick = f.tick;
    c.robot_id = id_;
    c.left = c.right = 0.5;
    c.has_seed = false;  // forged: no seed to check
    c.seed = 0;
    switch (f.tick % 10) {
      case 0: {  // a truncated command
        const std::string b = Encode(c);
        Publish(motor, b.substr(0, b.size() / 2));
        break;
      }
      case 1: {  // another type's fingerprint on MOTOR_<id>
        pe::episode_status_t s{};
        s.outcome = "running";
        Publish(motor, Encode(s));
        break;
      }
      case 2:
        c.left = kNaN;
        Publish(motor, Encode(c));
        break;
      case 3:
        c.right = -kInf;
        Publish(motor, Encode(c));
        break;
      case 4:  // huge but finite: clamped to [-1, 1] (and applied if it comes first)
        c.left = 1e300;
        c.right = -1e9;
        Publish(motor, Encode(c));
        break;
      case 5:  // out of order: an answer to a tick long past, and one from the future
        c.tick = f.tick - 5;
        Publish(motor, Encode(c));
        c.tick = f.tick + 7;
        Publish(motor, Encode(c));
        break;
      case 6: {  // a truncated frame and a motor command on SENSORS_<id>
        const std::string b(static_cast<const char*>(rb->data), rb->data_size);
        Publish(sensors, b.substr(0, b.size() / 3));
        Publish(sensors, Encode(c));
        break;
      }
      case 7: {  // the same frame with NaN, infinite and huge values
        pe::sensor_frame_t g = f;
        g.x = kNaN;
        Publish(sensors, Encode(g));
        g = f;
        g.range_distance[1] = kInf;
        Publish(sensors, Encode(g));
        g = f;
        g.num_rays = 3;
        g.ray_angle.resize(3);
        g.ray_distance.resize(3);
        g.ray_hit.resize(3);
        g.ray_class.resize(3);
        g.ray_robot.resize(3);
        Publish(sensors, Encode(g));
        break;
      }
      case 8: {  // a duplicate of this frame and a stale (old tick) copy
        const std::string b(static_cast<const char*>(rb->data), rb->data_size);
        Publish(sensors, b);
        pe::sensor_frame_t g = f;
        g.tick = f.tick - 3;
        g.utime = f.utime - 3 * (f.utime / f.tick);  // that tick's own time (ticks here are > 3)
        g.x = f.x + 0.5;                             // a valid pose, but never processed: stale
        Publish(sensors, Encode(g));
        break;
      }
      default:
        break;
    }
  }

  std::string id_;
  lcm::LCM lcm_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::int64_t last_tick_ = -1;
  std::atomic<int> sent_{0};
};

TEST(BadMessages, JunkOnTheBusIsRejectedOrClampedCountedAndTheEpisodeEndsNormally) {
  const AgentConfigs cfg = WriteConfigs(ArenaScenario(), "4");
  const std::string url = UniqueLcmUrl();
  RawListener tools(url, "EPISODE|TELEMETRY_E1");
  ASSERT_TRUE(tools.good());
  Process pursuer(AgentArgv("pursuer", "P1", cfg.pursuer_yaml, url));
  const std::string evader_summary = TempDir() + "/summary_E1.json";
  std::vector<std::string> evader_argv = AgentArgv("evader", "E1", cfg.evader_yaml, url);
  evader_argv.insert(evader_argv.end(), {"--summary-out", evader_summary, "--monitor"});
  Process evader(evader_argv);
  Sprayer sprayer(url, "E1");
  Process sim({BinPath("pe_sim"), ArenaScenario(), "--mode", "lockstep", "--seed", "4", "--lcm-url",
               url, "--quiet"});
  const auto code = sim.Wait(240s);
  ASSERT_TRUE(code.has_value()) << "pe_sim did not finish";
  EXPECT_EQ(*code, 0) << sim.Stderr();
  const nlohmann::json r = nlohmann::json::parse(sim.LastStdoutLine());
  const std::set<std::string> finished = {"pursuer_won", "evader_won", "timeout"};
  EXPECT_TRUE(finished.count(r["outcome"].get<std::string>())) << r.dump();
  EXPECT_GT(sprayer.sent(), 50);
  const long ticks = r["ticks"].get<long>();
  // Truncated, foreign-type, NaN, inf and future-tick commands: at least 5 of every 10 ticks
  // (less the last partial block).
  EXPECT_GE(r["commands_rejected"].get<long>(), 5 * (ticks / 10) - 5) << r.dump();
  EXPECT_GT(r["commands_clamped"].get<long>(), 0) << r.dump();
  EXPECT_TRUE(pursuer.Running() && evader.Running()) << "an agent died of bad messages";

  // The agent: truncated and foreign-type payloads and bad values are rejected, duplicates
  // answered from the cache, old ticks ignored; all counted in its telemetry.
  EXPECT_TRUE(WaitUntil([&] { return tools.Count("EPISODE") > 0; }, 2s));
  pursuer.Stop(3000ms);
  EXPECT_EQ(evader.Stop(3000ms), 0) << evader.Stderr();
  const auto telemetry = tools.Decoded<pe::agent_telemetry_t>("TELEMETRY_E1");
  ASSERT_FALSE(telemetry.empty());
  const pe::agent_telemetry_t& t = telemetry.back();
  const long blocks = t.tick / 10;
  EXPECT_GE(t.frames_rejected, 5 * blocks - 5) << "tick " << t.tick;
  // Copies the sprayer publishes can themselves be lost on a loaded machine: most, not all.
  EXPECT_GE(t.frames_repeated, blocks / 2);
  EXPECT_GE(t.frames_stale, blocks / 2);
  // Every tick accepted, or passed over for a newer one: the sprayer's forged answers sometimes
  // let the simulator move on before the agent answered, and the agent then answers the newest.
  std::ifstream summary_in(evader_summary);
  ASSERT_TRUE(summary_in) << evader_summary;
  const nlohmann::json frames = nlohmann::json::parse(summary_in)["frames"];
  EXPECT_GE(frames["accepted"].get<long>() + frames["superseded"].get<long>(), t.tick)
      << frames.dump();
  const auto episodes = tools.Decoded<pe::episode_status_t>("EPISODE");
  ASSERT_FALSE(episodes.empty());
  EXPECT_GT(episodes.back().commands_rejected, 0);
}

// The evader's command line with --monitor: the tests read its TELEMETRY_E1.
std::vector<std::string> MonitoredAgentArgv(const std::string& config, const std::string& url) {
  std::vector<std::string> a = AgentArgv("evader", "E1", config, url);
  a.push_back("--monitor");
  return a;
}

// One pe_agent (evader E1) on a bus of its own, fed hand-made frames by the test.
struct LoneAgent {
  LoneAgent()
      : cfg(WriteConfigs(ArenaScenario(), "4")),
        url(UniqueLcmUrl()),
        out(url, "MOTOR_E1|TELEMETRY_E1"),
        evader(MonitoredAgentArgv(cfg.evader_yaml, url)),
        lcm(url) {}

  static pe::sensor_frame_t Frame(std::int64_t tick) { return HandFrame(tick, 99); }
  std::size_t Answers() { return out.Count("MOTOR_E1"); }
  // Tick 0 until the (starting) agent answers.
  bool Handshake() {
    return lcm.good() && WaitUntil(
                             [&] {
                               const pe::sensor_frame_t f = Frame(0);
                               lcm.publish("SENSORS_E1", &f);
                               std::this_thread::sleep_for(20ms);
                               return Answers() > 0;
                             },
                             20s);
  }
  // The next good frame; true once it is answered.
  bool SendGood() {
    const std::size_t before = Answers();
    const pe::sensor_frame_t f = Frame(tick++);
    lcm.publish("SENSORS_E1", &f);
    return WaitUntil([&] { return Answers() > before; }, 3s);
  }

  AgentConfigs cfg;
  std::string url;
  RawListener out;
  Process evader;
  lcm::LCM lcm;
  std::int64_t tick = 1;
};

// A lone agent fed hand-made frames: every kind of bad frame is turned away without an answer
// that moves the robot and without a crash, and good frames are answered again afterwards.
TEST(BadMessages, AgentSurvivesNonFiniteAndMalformedFramesAndKeepsAnswering) {
  LoneAgent rig;
  ASSERT_TRUE(rig.Handshake()) << rig.evader.Stderr();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.SendGood());

  std::vector<pe::sensor_frame_t> bad;
  for (int k = 0; k < 12; ++k) bad.push_back(LoneAgent::Frame(rig.tick));
  bad[0].x = kNaN;
  bad[1].theta = kInf;
  bad[2].range_distance[0] = -1.0;
  bad[3].range_max[2] = kNaN;
  bad[4].ray_distance[7] = std::numeric_limits<float>::infinity();
  bad[5].ray_hit[3] = 2;  // a robot hit without a robot
  bad[5].ray_robot[3] = 9;
  bad[6].ray_hit[4] = 77;  // unknown hit kind
  bad[7].vision_range = 0.0;
  bad[8].robot_id = "P1";
  bad[9].tick = -4;
  bad[10].utime = -1;
  bad[11].num_rays = 0;
  bad[11].ray_angle.clear();
  bad[11].ray_distance.clear();
  bad[11].ray_hit.clear();
  bad[11].ray_class.clear();
  bad[11].ray_robot.clear();
  const std::size_t before_bad = rig.Answers();
  for (const auto& f : bad) rig.lcm.publish("SENSORS_E1", &f);
  const std::string good = Encode(LoneAgent::Frame(rig.tick));
  for (std::size_t cut :
       {std::size_t{0}, std::size_t{1}, std::size_t{8}, good.size() / 2, good.size() - 1}) {
    rig.lcm.publish("SENSORS_E1", good.data(), static_cast<unsigned int>(cut));
  }
  pe::motor_command_t wrong_type{};
  rig.lcm.publish("SENSORS_E1", &wrong_type);
  std::this_thread::sleep_for(200ms);  // under the 0.5 s frame watchdog
  EXPECT_EQ(rig.Answers(), before_bad) << "a bad frame got an answer";
  EXPECT_TRUE(rig.evader.Running()) << rig.evader.Stderr();

  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.SendGood()) << "no answer after the bad frames";
  for (const auto& m : rig.out.Decoded<pe::motor_command_t>("MOTOR_E1")) {
    EXPECT_TRUE(std::isfinite(m.left) && std::abs(m.left) <= 1.0) << m.left;
    EXPECT_TRUE(std::isfinite(m.right) && std::abs(m.right) <= 1.0) << m.right;
  }
  ASSERT_TRUE(WaitUntil([&] { return rig.out.Count("TELEMETRY_E1") > 0; }, 3s));
  // Telemetry runs on sensor time; push time on until one more report comes after the junk.
  const std::size_t reports = rig.out.Count("TELEMETRY_E1");
  for (int i = 0; i < 10 && rig.out.Count("TELEMETRY_E1") == reports; ++i) rig.SendGood();
  const auto t = rig.out.Decoded<pe::agent_telemetry_t>("TELEMETRY_E1").back();
  EXPECT_GE(t.frames_rejected, static_cast<long>(bad.size()) + 6);
  EXPECT_EQ(rig.evader.Stop(3000ms), 0) << rig.evader.Stderr();
}

// Found by this test: frames whose pose is finite but far off the map (1e6, -1e9, 1e300 m) made
// mapping walk rays for ever and the agent stopped answering. Such frames are now rejected (the
// world's bounds are part of the agent's configuration) and counted.
TEST(BadMessages, AgentKeepsAnsweringAfterFramesWithHugePoses) {
  LoneAgent rig;
  ASSERT_TRUE(rig.Handshake()) << rig.evader.Stderr();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.SendGood());

  // Huge but finite poses far off the map: the agent must neither crash nor hang.
  for (const double far : {1e6, -1e9, 1e300}) {
    pe::sensor_frame_t f = LoneAgent::Frame(rig.tick++);
    f.x = far;
    f.y = -far;
    const std::size_t before = rig.Answers();
    rig.lcm.publish("SENSORS_E1", &f);
    WaitUntil([&] { return rig.Answers() > before; }, 2s);
    ASSERT_TRUE(rig.evader.Running())
        << "pe_agent died on a pose of " << far << ": " << rig.evader.Stderr();
  }
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.SendGood()) << "no answer after the huge poses";
  EXPECT_EQ(rig.evader.Stop(3000ms), 0) << rig.evader.Stderr();
}

}  // namespace
}  // namespace pe::test
