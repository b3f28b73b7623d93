// pe_sim: the simulator process. Loads a scenario and its map, runs one episode in lockstep or real
// time over LCM, and prints one JSON line with the outcome as its last line on stdout.

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>

#include "common/cli_checks.hpp"
#include "common/git_commit.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "simulator/lcm_bridge.hpp"
#include "simulator/lockstep_clock.hpp"
#include "simulator/realtime_clock.hpp"
#include "simulator/truth_csv.hpp"

namespace {

constexpr int kExitAborted = 3;

struct Options {
  std::string scenario;
  std::string mode = "realtime";
  double speed = 1.0;
  std::optional<std::uint64_t> seed;
  std::optional<std::int64_t> nonce;
  std::string lcm_url;
  double resend_ms = 20.0;
  double silence_timeout_s = 5.0;
  double startup_timeout_s = 30.0;
  double watchdog_s = 0.25;
  double agent_timeout_s = 2.0;
  bool abort_on_silent_agent = false;
  pe::sim::FaultOptions faults;
  std::string truth_out;
  bool monitor = false;
  bool quiet = false;
};

std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::int64_t RandomNonce() {
  std::random_device rd;
  const std::uint64_t v = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
  return static_cast<std::int64_t>(v & 0x7fffffffffffffffULL);
}

// SIGINT/SIGTERM arrive on a file descriptor that the bus waits on with the LCM socket, so that no
// signal handler (and no global flag) is needed.
int BlockStopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigprocmask(SIG_BLOCK, &set, nullptr);
  return signalfd(-1, &set, SFD_CLOEXEC);
}

int Run(const Options& opt, int stop_fd) {
  pe::Scenario scenario = pe::LoadScenario(opt.scenario);
  const pe::MapData map = pe::LoadMap(scenario.map_path);
  pe::CheckScenarioOnMap(scenario, map.grid);
  if (map.transparent_pixels > 0) {
    std::cerr << "pe_sim: warning: picture " << map.image_path << " has " << map.transparent_pixels
              << " transparent pixels; their stored colour decides free or obstacle (alpha is "
                 "ignored), which may not be what the picture shows over a background\n";
  }
  if (opt.seed) scenario.seed = *opt.seed;
  const std::int64_t nonce = opt.nonce ? *opt.nonce : RandomNonce();

  std::vector<std::string> ids;
  for (const pe::RobotSpec& r : scenario.robots) ids.push_back(r.id);
  pe::sim::LcmBridge bridge(opt.lcm_url, ids, stop_fd, opt.monitor);
  std::unique_ptr<pe::sim::TruthCsvBus> csv;
  if (!opt.truth_out.empty()) {
    csv = std::make_unique<pe::sim::TruthCsvBus>(bridge, scenario, opt.truth_out);
  }
  pe::sim::Bus& bus = csv ? static_cast<pe::sim::Bus&>(*csv) : bridge;
  pe::sim::Simulation sim(scenario, map.grid, nonce);
  pe::sim::Link link(bus, nonce, opt.faults, scenario.seed);
  link.ExpectAgentSeeds(ids, scenario.seed);

  pe::provenance_t prov;
  prov.nonce = nonce;
  prov.utime = 0;
  prov.scenario_path = scenario.path;
  prov.scenario_yaml = scenario.text;
  prov.map_path = scenario.map_path;
  prov.map_sha256 = map.image_sha256;
  prov.git_commit = pe::GitCommit();
  prov.seed = static_cast<std::int64_t>(scenario.seed);
  prov.clock_mode = opt.mode;
  bridge.PublishProvenance(prov);
  if (!opt.quiet) {
    std::cerr << "pe_sim: " << scenario.path << " (" << scenario.robots.size() << " robots, map "
              << map.image_path << "), " << opt.mode << ", seed " << scenario.seed << ", nonce "
              << nonce << ", LCM '" << opt.lcm_url << "'"
              << (opt.monitor ? "" : "; no TRUTH on the bus (--monitor publishes it)") << "\n";
  }

  std::optional<pe::sim::LockstepTiming> timing;
  if (opt.mode == "lockstep") {
    pe::sim::LockstepSettings s;
    s.resend_s = opt.resend_ms / 1000.0;
    s.silence_timeout_s = opt.silence_timeout_s;
    s.startup_timeout_s = opt.startup_timeout_s;
    timing = pe::sim::RunLockstep(sim, link, s);
  } else {
    pe::sim::RealtimeSettings s;
    s.speed = opt.speed;
    s.watchdog_s = opt.watchdog_s;
    s.agent_timeout_s = opt.agent_timeout_s;
    s.abort_on_silent_agent = opt.abort_on_silent_agent;
    pe::sim::RunRealtime(sim, link, s);
  }

  // The final EPISODE three times (UDP may lose one), then the provenance again.
  pe::episode_status_t status;
  sim.FillStatus(link.counters(), status);
  for (int i = 0; i < 3; ++i) bridge.PublishEpisode(status);
  prov.utime = sim.utime();
  bridge.PublishProvenance(prov);

  // An aborted episode says why on stderr too (also under --quiet: it is an error), for whoever
  // started pe_sim by hand; the reason is in the result line as well.
  if (sim.state().outcome == pe::sim::Outcome::kAborted && status.reason != "interrupted") {
    std::cerr << "pe_sim: episode aborted: " << status.reason << "\n";
  }
  const pe::sim::LinkCounters& c = link.counters();
  std::ostringstream j;
  j.precision(10);
  j << "{\"outcome\":" << JsonString(status.outcome) << ",\"reason\":" << JsonString(status.reason)
    << ",\"sim_time_s\":" << status.elapsed_s << ",\"ticks\":" << sim.tick()
    << ",\"evader_goal_distance_in\":" << status.evader_goal_distance_m / pe::kMetresPerInch
    << ",\"pursuer_evader_distance_in\":" << status.pursuer_evader_distance_m / pe::kMetresPerInch
    << ",\"seed\":" << scenario.seed << ",\"nonce\":" << nonce
    << ",\"frames_sent\":" << c.frames_sent << ",\"frames_resent\":" << c.frames_resent
    << ",\"commands_received\":" << c.commands_received
    << ",\"commands_rejected\":" << c.commands_rejected
    << ",\"commands_clamped\":" << c.commands_clamped << ",\"digest\":{\"sensors\":\""
    << pe::sim::DigestHex(sim.digest().sensors()) << "\",\"motor\":\""
    << pe::sim::DigestHex(sim.digest().motor()) << "\",\"truth\":\""
    << pe::sim::DigestHex(sim.digest().truth()) << "\"}";
  if (timing) {
    // Lockstep: wall time until every robot answered tick 0, and of the ticks after it.
    j << ",\"startup_wall_s\":" << timing->startup_wall_s
      << ",\"ticks_wall_s\":" << timing->ticks_wall_s;
  }
  j << "}";
  std::cout << j.str() << std::endl;
  return sim.state().outcome == pe::sim::Outcome::kAborted ? kExitAborted : 0;
}

}  // namespace

int main(int argc, char** argv) {
  // First, so that a stop during loading is not lost: it ends the episode at its first wait.
  const int stop_fd = BlockStopSignals();
  Options opt;
  CLI::App app{"pe_sim: the pursuit-evasion simulator (one episode over LCM)"};
  app.add_option("scenario", opt.scenario, "scenario YAML file")->required();
  app.add_option("--mode", opt.mode, "clock: lockstep (batch, tests) or realtime (by hand)")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--speed", opt.speed, "realtime: simulated seconds per wall second")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  app.add_option("--seed", opt.seed, "episode seed (overrides the scenario's)")
      ->check(pe::SeedCheck());
  app.add_option("--nonce", opt.nonce, "episode nonce (default: random)");
  app.add_option("--lcm-url", opt.lcm_url, "LCM URL (default: LCM's own)");
  app.add_option("--resend-ms", opt.resend_ms, "lockstep: resend an unanswered frame after [ms]")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  app.add_option("--silence-timeout-s", opt.silence_timeout_s,
                 "lockstep: abort when a robot is silent this long [s]")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  app.add_option("--startup-timeout-s", opt.startup_timeout_s,
                 "lockstep: wait this long for every robot's first command [s]")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  app.add_option("--watchdog-s", opt.watchdog_s,
                 "realtime: stop a robot whose last command is older (simulated time) [s]")
      ->check(CLI::Range(0.001, 60.0))
      ->capture_default_str();
  app.add_option("--agent-timeout-s", opt.agent_timeout_s,
                 "realtime: a robot whose newest command answers a frame this old (simulated "
                 "time) has a dead agent, named in EPISODE's reason [s]")
      ->check(CLI::Range(0.01, 3600.0))
      ->capture_default_str();
  app.add_flag("--abort-on-silent-agent", opt.abort_on_silent_agent,
               "realtime: end the episode as aborted when an agent is dead (--agent-timeout-s)");
  app.add_option("--test-drop-frames", opt.faults.drop_frames_p,
                 "TEST OPTION: drop this share of outgoing sensor frames")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--test-drop-commands", opt.faults.drop_commands_p,
                 "TEST OPTION: ignore this share of received commands, as if lost")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--test-duplicate-frames", opt.faults.duplicate_frames_p,
                 "TEST OPTION: send this share of sensor frames twice")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--test-crash-at-tick", opt.faults.crash_at_tick,
                 "TEST OPTION: die by SIGKILL, printing nothing, on reaching this tick")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 40));
  app.add_option("--truth-out", opt.truth_out,
                 "also write the ground-truth paths to this CSV file (tick,t_s,<ID>_x_m,...)");
  app.add_flag("--monitor", opt.monitor,
               "publish TRUTH every tick, for a viewer or logger (EPISODE and PROVENANCE are "
               "always published)");
  app.add_flag("--quiet", opt.quiet, "no start-up line on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "pe_sim: " << e.what() << "\n";
    return pe::kExitBadInput;
  }
  try {
    return Run(opt, stop_fd);
  } catch (const pe::InputError& e) {
    std::cerr << "pe_sim: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_sim: " << e.what() << "\n";
    return 1;
  }
}
