// pe_sim as a real process over LCM, with in-process fake agents (threads with their own
// lcm::LCM on the test's own URL): lockstep advances, survives drops bit for bit, aborts naming a
// silent robot, ends on SIGTERM; real time stops a robot whose commands stop; bad input exits 2.

#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <fstream>
#include <future>
#include <lcm/lcm-cpp.hpp>
#include <map>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <pe/episode_status_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/sensor_frame_t.hpp>
#include <pe/world_state_t.hpp>
#include <sstream>
#include <thread>

#include "tests/support/process.hpp"

namespace {

using namespace std::chrono_literals;
using pe::test::BinPath;
using pe::test::Process;

constexpr std::int64_t kNonce = 4242;

// Runs an lcm::LCM in a thread until destroyed; subclasses subscribe in Setup().
class LcmThread {
 public:
  virtual ~LcmThread() = default;

 protected:
  void Start(const std::string& url) {
    std::promise<void> ready;
    auto f = ready.get_future();
    thread_ = std::thread([this, url, &ready] {
      lcm::LCM lcm(url);
      Setup(lcm);
      ready.set_value();
      while (!stop_) lcm.handleTimeout(10);
    });
    f.wait();
  }
  void Join() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  virtual void Setup(lcm::LCM& lcm) = 0;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// Answers SENSORS_<id> with MOTOR_<id>: a pure function of the frame (so a resent frame gets the
// same answer), until tick `silent_from`.
class FakeAgent : public LcmThread {
 public:
  FakeAgent(const std::string& url, std::string id, std::int64_t silent_from = -1)
      : id_(std::move(id)), silent_from_(silent_from) {
    Start(url);
  }
  ~FakeAgent() override { Join(); }
  int frames() const { return frames_; }

 private:
  void Setup(lcm::LCM& lcm) override {
    lcm_ = &lcm;
    lcm.subscribe("SENSORS_" + id_, &FakeAgent::OnFrame, this)->setQueueCapacity(1000);
  }
  void OnFrame(const lcm::ReceiveBuffer*, const std::string&, const pe::sensor_frame_t* f) {
    ++frames_;
    if (f->nonce != kNonce) return;
    if (silent_from_ >= 0 && f->tick >= silent_from_) return;
    pe::motor_command_t m;
    m.nonce = f->nonce;
    m.utime = f->utime;
    m.tick = f->tick;
    m.robot_id = id_;
    m.has_seed = false;  // scripted: no seed to check
    m.seed = 0;
    const bool near = f->range_distance[0] < f->range_max[0] ||
                      f->range_distance[1] < f->range_max[1] ||
                      f->range_distance[2] < f->range_max[2];
    m.left = 1.0;
    m.right = near ? -1.0 : (f->tick % 40 < 20 ? 0.9 : 1.0);
    lcm_->publish("MOTOR_" + id_, &m);
  }

  std::string id_;
  std::int64_t silent_from_;
  lcm::LCM* lcm_ = nullptr;
  std::atomic<int> frames_{0};
};

// Records TRUTH (raw bytes per tick) and the last EPISODE.
class Recorder : public LcmThread {
 public:
  explicit Recorder(const std::string& url) { Start(url); }
  ~Recorder() override { Join(); }
  std::map<std::int64_t, std::string> truth() {
    std::lock_guard<std::mutex> l(mu_);
    return truth_;
  }
  std::map<std::int64_t, pe::world_state_t> states() {
    std::lock_guard<std::mutex> l(mu_);
    return states_;
  }
  pe::episode_status_t last_episode() {
    std::lock_guard<std::mutex> l(mu_);
    return episode_;
  }

 private:
  void Setup(lcm::LCM& lcm) override {
    lcm.subscribe("TRUTH", &Recorder::OnTruth, this)->setQueueCapacity(10000);
    lcm.subscribe("EPISODE", &Recorder::OnEpisode, this)->setQueueCapacity(100);
  }
  void OnTruth(const lcm::ReceiveBuffer* rb, const std::string&, const pe::world_state_t* w) {
    std::lock_guard<std::mutex> l(mu_);
    truth_[w->tick] = std::string(static_cast<const char*>(rb->data), rb->data_size);
    states_[w->tick] = *w;
  }
  void OnEpisode(const lcm::ReceiveBuffer*, const std::string&, const pe::episode_status_t* e) {
    std::lock_guard<std::mutex> l(mu_);
    episode_ = *e;
  }
  std::mutex mu_;
  std::map<std::int64_t, std::string> truth_;
  std::map<std::int64_t, pe::world_state_t> states_;
  pe::episode_status_t episode_{};
};

// Counts messages on one channel, to wait for the simulator to be up instead of sleeping.
class Counter : public LcmThread {
 public:
  Counter(const std::string& url, std::string channel) : channel_(std::move(channel)) {
    Start(url);
  }
  ~Counter() override { Join(); }
  // Waits (bounded) until at least n messages were heard.
  bool WaitFor(int n, std::chrono::milliseconds timeout = 10s) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (count_ < n && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(5ms);
    return count_ >= n;
  }

 private:
  void Setup(lcm::LCM& lcm) override { lcm.subscribe(channel_, &Counter::On, this); }
  void On(const lcm::ReceiveBuffer*, const std::string&) { ++count_; }
  std::string channel_;
  std::atomic<int> count_{0};
};

std::string Scenario(double time_limit_s) {
  const std::string path = pe::test::TempDir() + "/open_test.yaml";
  std::ifstream in(pe::test::SourcePath("maps/scenarios/open.yaml"));
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const auto at = text.find("../open.yaml");
  text.replace(at, 12, pe::test::SourcePath("maps/open.yaml"));
  const auto t = text.find("time_limit_s: 120");
  text.replace(t, 17, "time_limit_s: " + std::to_string(time_limit_s));
  std::ofstream(path) << text;
  return path;
}

// Writes `scenario` (one of Scenario()'s) with its map replaced by `map_yaml` to `out`; returns
// out.
std::string OnMap(const std::string& scenario, const std::string& map_yaml,
                  const std::string& out) {
  std::ifstream in(scenario);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string open = pe::test::SourcePath("maps/open.yaml");
  text.replace(text.find(open), open.size(), map_yaml);
  std::ofstream(out) << text;
  return out;
}

// The raw value of a key in a flat JSON line.
std::string Field(const std::string& json, const std::string& key) {
  const auto k = json.find("\"" + key + "\":");
  if (k == std::string::npos) return "(missing)";
  auto v = k + key.size() + 3;
  if (json[v] == '"') return json.substr(v + 1, json.find('"', v + 1) - v - 1);
  return json.substr(v, json.find_first_of(",}", v) - v);
}

std::vector<std::string> SimArgs(const std::string& scenario, const std::string& url,
                                 std::vector<std::string> extra) {
  // --monitor: the tests read TRUTH.
  std::vector<std::string> a = {BinPath("pe_sim"), scenario,    "--nonce",   std::to_string(kNonce),
                                "--quiet",         "--monitor", "--lcm-url", url};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

struct Episode {
  int exit_code = -1;
  std::string json;
  std::string err;
  std::map<std::int64_t, std::string> truth;
  std::map<std::int64_t, pe::world_state_t> states;
};

Episode RunLockstep(const std::string& scenario, std::vector<std::string> extra,
                    std::int64_t evader_silent_from = -1) {
  const std::string url = pe::test::UniqueLcmUrl();
  Recorder rec(url);
  FakeAgent p(url, "P1");
  FakeAgent e(url, "E1", evader_silent_from);
  extra.insert(extra.begin(), {"--mode", "lockstep"});
  Process sim(SimArgs(scenario, url, extra));
  Episode ep;
  const auto code = sim.Wait(60s);
  ep.exit_code = code ? *code : sim.Stop();
  std::this_thread::sleep_for(50ms);  // let the last TRUTH arrive
  ep.json = sim.LastStdoutLine();
  ep.err = sim.Stderr();
  ep.truth = rec.truth();
  ep.states = rec.states();
  return ep;
}

TEST(Lockstep, EpisodeAdvancesAndTruthIsIdenticalWithLossesAndDuplicates) {
  const std::string scenario = Scenario(8.0);  // 160 ticks
  const Episode clean = RunLockstep(scenario, {});
  ASSERT_EQ(clean.exit_code, 0) << clean.err << clean.json;
  EXPECT_EQ(Field(clean.json, "ticks"), "160") << clean.json;
  EXPECT_EQ(Field(clean.json, "outcome"), "timeout") << clean.json;
  EXPECT_EQ(Field(clean.json, "nonce"), std::to_string(kNonce));
  ASSERT_GE(clean.truth.size(), 150u);
  const auto& last = clean.states.rbegin()->second;
  EXPECT_GT(last.robots[0].distance_travelled_m, 2.0);  // both robots moved several lengths
  EXPECT_GT(last.robots[1].distance_travelled_m, 2.0);

  const Episode lossy =
      RunLockstep(scenario, {"--test-drop-frames", "0.1", "--test-drop-commands", "0.1",
                             "--test-duplicate-frames", "0.1", "--resend-ms", "5"});
  ASSERT_EQ(lossy.exit_code, 0) << lossy.err << lossy.json;
  EXPECT_GT(std::stoll(Field(lossy.json, "frames_resent")), 0) << lossy.json;
  for (const char* k : {"outcome", "ticks", "sim_time_s", "evader_goal_distance_in",
                        "pursuer_evader_distance_in"}) {
    EXPECT_EQ(Field(lossy.json, k), Field(clean.json, k)) << k;
  }
  // Bit for bit on every tick both recorders heard.
  int compared = 0;
  for (const auto& [tick, bytes] : clean.truth) {
    const auto it = lossy.truth.find(tick);
    if (it == lossy.truth.end()) continue;
    EXPECT_EQ(it->second, bytes) << "tick " << tick;
    ++compared;
  }
  EXPECT_GE(compared, 140);
}

// A map picture with transparent pixels loads (their stored colour counts, as in cv::imread), and
// pe_sim says so, naming the picture.
TEST(Lockstep, APictureWithTransparentPixelsIsNamedInAWarning) {
  const std::string dir = pe::test::TempDir();
  cv::Mat bgra;
  cv::cvtColor(cv::imread(pe::test::SourcePath("maps/open.png"), cv::IMREAD_COLOR), bgra,
               cv::COLOR_BGR2BGRA);
  for (int y = 0; y < bgra.rows; ++y) {
    for (int x = 0; x < bgra.cols; ++x) {
      cv::Vec4b& p = bgra.at<cv::Vec4b>(y, x);
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) p[3] = 0;  // a transparent background
    }
  }
  ASSERT_TRUE(cv::imwrite(dir + "/clear.png", bgra));
  std::ofstream(dir + "/clear.yaml")
      << "image: clear.png\nresolution: 0.0254\norigin: [0.0, 0.0, 0.0]\n"
         "obstacle_colours:\n  - {min_rgb: [0, 0, 0], max_rgb: [100, 100, 100]}\n";
  const Episode ep =
      RunLockstep(OnMap(Scenario(1.0), dir + "/clear.yaml", dir + "/clear_scenario.yaml"), {});
  EXPECT_EQ(ep.exit_code, 0) << ep.err;
  EXPECT_NE(ep.err.find("warning: picture " + dir + "/clear.png has"), std::string::npos) << ep.err;
  EXPECT_NE(ep.err.find("transparent pixels"), std::string::npos) << ep.err;
}

TEST(Lockstep, SilentRobotAbortsTheEpisodeNamingIt) {
  const auto t0 = std::chrono::steady_clock::now();
  const Episode ep = RunLockstep(Scenario(30.0), {"--silence-timeout-s", "1"}, 20);
  EXPECT_EQ(ep.exit_code, 3) << ep.err << ep.json;
  EXPECT_EQ(Field(ep.json, "outcome"), "aborted");
  const std::string reason = Field(ep.json, "reason");
  EXPECT_NE(reason.find("E1"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("P1"), std::string::npos) << reason;
  EXPECT_EQ(Field(ep.json, "ticks"), "20");
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 10s);
}

TEST(Lockstep, StartupHandshakeWaitsForLateAgents) {
  const std::string url = pe::test::UniqueLcmUrl();
  Counter frames(url, "SENSORS_E1");
  const std::string csv = pe::test::TempDir() + "/truth.csv";
  Process sim(SimArgs(Scenario(1.0), url, {"--mode", "lockstep", "--truth-out", csv}));
  ASSERT_TRUE(frames.WaitFor(3));  // tick 0 is being repeated: nobody answers yet
  FakeAgent p(url, "P1");
  FakeAgent e(url, "E1");
  const auto code = sim.Wait(30s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << sim.Stderr();
  const std::string json = sim.LastStdoutLine();
  EXPECT_EQ(Field(json, "ticks"), "20");
  EXPECT_GT(std::stoll(Field(json, "frames_resent")), 0) << json;
  // --truth-out: a header, the starts, then one row per tick.
  std::ifstream in(csv);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 22u);
  EXPECT_EQ(lines[0].rfind("tick,t_s,P1_x_m,P1_y_m,P1_theta_rad,P1_blocked,E1_x_m,E1_y_m", 0), 0u);
  EXPECT_EQ(lines[21].rfind("19,1,", 0), 0u) << lines[21];
}

TEST(Lockstep, SigtermEndsTheEpisodeAsInterrupted) {
  const std::string url = pe::test::UniqueLcmUrl();
  Recorder rec(url);
  Counter frames(url, "SENSORS_P1");
  Process sim(SimArgs(Scenario(10.0), url, {"--mode", "lockstep"}));
  ASSERT_TRUE(frames.WaitFor(1));
  sim.Signal(SIGTERM);
  const auto code = sim.Wait(5s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 3);
  EXPECT_EQ(Field(sim.LastStdoutLine(), "reason"), "interrupted");
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(rec.last_episode().state, int{pe::episode_status_t::ABORTED});
  EXPECT_EQ(rec.last_episode().nonce, kNonce);
}

TEST(Realtime, WatchdogStopsARobotWhoseCommandsStopAndAMissingAgentStandsStill) {
  const std::string url = pe::test::UniqueLcmUrl();
  Recorder rec(url);
  FakeAgent p(url, "P1", 20);  // answers ticks 0..19 only; no E1 agent at all
  Process sim(SimArgs(Scenario(2.5), url, {"--mode", "realtime", "--speed", "5"}));
  const auto code = sim.Wait(20s);
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << sim.Stderr();
  std::this_thread::sleep_for(50ms);
  const auto states = rec.states();
  ASSERT_GE(states.size(), 40u);
  bool moved_early = false;
  for (const auto& [tick, w] : states) {
    if (tick < 18 && w.robots[0].left_mps != 0.0) moved_early = true;
    // 250 ms of simulated time is 5 ticks; allow a few more for commands in flight.
    if (tick >= 32) {
      EXPECT_EQ(w.robots[0].left_mps, 0.0) << "tick " << tick;
    }
    EXPECT_EQ(w.robots[1].distance_travelled_m, 0.0) << "tick " << tick;
  }
  EXPECT_TRUE(moved_early);
}

TEST(BadInput, FlagsAndFilesExitTwoNamingTheCulprit) {
  const std::string scenario = Scenario(1.0);
  const auto run = [](std::vector<std::string> args) {
    args.insert(args.begin(), BinPath("pe_sim"));
    return pe::test::Run(args, 20s);
  };
  auto r = run({"/nonexistent/s.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("/nonexistent/s.yaml"), std::string::npos) << r.err;
  r = run({scenario, "--mode", "warp"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--mode"), std::string::npos) << r.err;
  r = run({scenario, "--speed", "fast"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--speed"), std::string::npos) << r.err;
  r = run({scenario, "--frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;
  r = run({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("scenario"), std::string::npos) << r.err;
  // A map whose picture is not a picture.
  const std::string dir = pe::test::TempDir();
  std::ofstream(dir + "/bad.png") << "not a picture";
  std::ofstream(dir + "/bad.yaml") << "image: bad.png\nresolution: 0.0254\norigin: [0, 0, 0]\n";
  r = run({OnMap(scenario, dir + "/bad.yaml", dir + "/s.yaml")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml: image"), std::string::npos) << r.err;
}

}  // namespace
