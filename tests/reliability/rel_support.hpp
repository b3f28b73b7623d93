#pragma once
// Helpers of the reliability tests: bounded waits, the processes of one episode (found in /proc
// by the episode's unique LCM URL), agent configurations written by pe_run, and a raw LCM
// listener that keeps every message of chosen channels.

#include <lcm/lcm-cpp.hpp>
#include <pe/sensor_frame_t.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/process.hpp"
#include "tools/pe_soak/proc_scan.hpp"

namespace pe::test {

inline const std::string& ArenaScenario() {
  static const std::string path = SourcePath("maps/scenarios/arena_0pct.yaml");
  return path;
}

// The open scenario with a short time limit, its map path made absolute.
inline std::string ShortOpenScenario(double time_limit_s) {
  const std::string path = TempDir() + "/open_short.yaml";
  std::ifstream in(SourcePath("maps/scenarios/open.yaml"));
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("../open.yaml"), 12, SourcePath("maps/open.yaml"));
  text.replace(text.find("time_limit_s: 120"), 17, "time_limit_s: " + std::to_string(time_limit_s));
  std::ofstream(path) << text;
  return path;
}

// Polls `done` every 5 ms until it holds or `limit` passes; returns done().
inline bool WaitUntil(const std::function<bool()>& done, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!done() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return done();
}

// The live processes whose command line names `url` (each test's URL is unique).
inline std::vector<soak::ProcInfo> EpisodeProcesses(const std::string& url) {
  return soak::FindProcesses(url);
}
inline std::string Describe(const std::vector<soak::ProcInfo>& procs) {
  std::string s;
  for (const auto& p : procs) s += std::to_string(p.pid) + ": " + p.cmdline + "\n";
  return s;
}
// Waits (bounded) until no process names `url`; returns what is left.
inline std::vector<soak::ProcInfo> LeftBehind(const std::string& url,
                                              std::chrono::milliseconds grace) {
  WaitUntil([&] { return EpisodeProcesses(url).empty(); }, grace);
  return EpisodeProcesses(url);
}

// Writes the agents' configurations for a scenario with `pe_run --write-configs`.
struct AgentConfigs {
  std::string dir;
  std::string pursuer_yaml;
  std::string evader_yaml;
};
inline AgentConfigs WriteConfigs(const std::string& scenario, const std::string& seed,
                                 const std::vector<std::string>& sets = {}) {
  AgentConfigs c;
  c.dir = TempDir();
  std::vector<std::string> argv = {BinPath("pe_run"), scenario, "--seed", seed,
                                   "--write-configs", c.dir};
  for (const std::string& s : sets) argv.insert(argv.end(), {"--set", s});
  const RunResult r = Run(argv, std::chrono::seconds(30));
  if (r.exit_code != 0) throw std::runtime_error("pe_run --write-configs failed: " + r.err);
  c.pursuer_yaml = c.dir + "/agent_P1.yaml";
  c.evader_yaml = c.dir + "/agent_E1.yaml";
  return c;
}

inline std::vector<std::string> AgentArgv(const std::string& role, const std::string& id,
                                          const std::string& config, const std::string& url,
                                          const std::vector<std::string>& prefix = {}) {
  std::vector<std::string> a = prefix;
  a.insert(a.end(), {BinPath("pe_agent"), "--role", role, "--id", id, "--config", config,
                     "--lcm-url", url, "--quiet"});
  return a;
}

// A well-formed frame for robot E1 of the arena scenario's configuration (180 rays, nothing in
// sight), for driving a lone pe_agent by hand.
inline pe::sensor_frame_t HandFrame(std::int64_t tick, std::int64_t nonce) {
  constexpr double kIn = 0.0254;
  pe::sensor_frame_t f;
  f.nonce = nonce;
  f.utime = tick * 50000;
  f.tick = tick;
  f.robot_id = "E1";
  f.x = 540 * kIn;
  f.y = (60 + static_cast<double>(tick) * 0.5) * kIn;
  f.theta = 2.0;
  const double angles[3] = {0.0, M_PI / 4, -M_PI / 4}, max_m[3] = {12 * kIn, 18 * kIn, 18 * kIn};
  for (int i = 0; i < 3; ++i) {
    f.range_angle[i] = angles[i];
    f.range_max[i] = max_m[i];
    f.range_distance[i] = max_m[i];
  }
  f.num_rays = 180;
  for (int i = 0; i < 180; ++i) {
    f.ray_angle.push_back(static_cast<float>(-M_PI + i * 2 * M_PI / 180));
    f.ray_distance.push_back(static_cast<float>(240 * kIn));
    f.ray_hit.push_back(0);
    f.ray_class.push_back(0);
    f.ray_robot.push_back(-1);
  }
  f.num_robot_ids = 2;
  f.robot_ids = {"P1", "E1"};
  f.vision_range = 240 * kIn;
  return f;
}

// Keeps every raw message of the channels matching a regex, in a background thread.
class RawListener {
 public:
  struct Event {
    std::string channel;
    std::string payload;
    std::chrono::steady_clock::time_point at;
  };
  RawListener(const std::string& url, const std::string& channel_regex) : lcm_(url) {
    if (!lcm_.good()) return;
    lcm_.subscribeFunction(
            channel_regex,
            +[](const lcm::ReceiveBuffer* rb, const std::string& ch, RawListener* self) {
              std::lock_guard<std::mutex> l(self->mu_);
              self->events_.push_back(
                  {ch, std::string(static_cast<const char*>(rb->data), rb->data_size),
                   std::chrono::steady_clock::now()});
            },
            this)
        ->setQueueCapacity(100000);
    thread_ = std::thread([this] {
      while (!stop_) lcm_.handleTimeout(10);
    });
  }
  ~RawListener() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool good() { return lcm_.good(); }
  std::vector<Event> Events() {
    std::lock_guard<std::mutex> l(mu_);
    return events_;
  }
  // The messages of one channel decoded as T (undecodable ones skipped).
  template <typename T>
  std::vector<T> Decoded(const std::string& channel) {
    std::vector<T> out;
    for (const Event& e : Events()) {
      if (e.channel != channel) continue;
      T m;
      if (m.decode(e.payload.data(), 0, static_cast<int>(e.payload.size())) >= 0) {
        out.push_back(std::move(m));
      }
    }
    return out;
  }
  std::size_t Count(const std::string& channel) {
    std::lock_guard<std::mutex> l(mu_);
    std::size_t n = 0;
    for (const Event& e : events_) n += e.channel == channel;
    return n;
  }

 private:
  lcm::LCM lcm_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::mutex mu_;
  std::vector<Event> events_;
};

}  // namespace pe::test
