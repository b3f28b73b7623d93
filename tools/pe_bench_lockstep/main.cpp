// pe_bench_lockstep [SCENARIO] [--episodes N]: plays whole lockstep episodes with all three
// processes over LCM and prints, per episode and as a last JSON line (medians over the episodes):
//   rtf                 simulated seconds after the first frame over the wall time of those ticks
//                       (pe_sim's ticks_wall_s); start-up is reported on its own
//   rtf_whole           simulated seconds over the launcher's whole episode wall time
//   startup_s           launcher wall time not spent in ticks (processes up, first frame answered)
//   tick_rtt_us         wall time per tick (frames out, both agents' tasks, commands back, physics)
//   cpu_ms_per_tick     CPU (user + system) of every process of the episode, per tick, from the
//                       children's rusage (wait4)
//   ctx_switches_per_tick  voluntary + involuntary context switches of those processes, per tick
// With --baseline-bin DIR, another build's pe_bench_lockstep (for example the parent commit's)
// plays the same seeds, one episode each, alternating with this build's, and both are printed
// with the ratio of this build's rtf to the baseline's.
// --monitor: this build's episodes publish the monitor channels (TRUTH, TELEMETRY, BELIEF), as a
// logged or viewed episode does; the baseline is run without it (builds before it always did).

#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "agent/settings_schema.hpp"
#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tools/launch/agent_configs.hpp"
#include "tools/launch/child_process.hpp"
#include "tools/launch/episode.hpp"

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double LoadAverage() {
  double load[1] = {0.0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

struct ChildUsage {
  double cpu_s = 0.0;
  double switches = 0.0;
};

ChildUsage Children() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  const auto secs = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return {secs(u.ru_utime) + secs(u.ru_stime), static_cast<double>(u.ru_nvcsw + u.ru_nivcsw)};
}

// One build's figures, episode by episode.
struct Series {
  std::vector<double> rtf, rtf_whole, startup_s, rtt_us, cpu_ms, switches;
  int failed = 0;

  // A baseline older than the start-up split prints only the whole-episode figure, as "rtf": it
  // counts as rtf_whole, and this series then has no rtf over the ticks.
  void Add(const nlohmann::json& e) {
    const bool split = e.contains("startup_s");
    if (split) {
      rtf.push_back(e.value("rtf", 0.0));
      startup_s.push_back(e["startup_s"].get<double>());
    }
    rtf_whole.push_back(e.value("rtf_whole", e.value("rtf", 0.0)));
    rtt_us.push_back(e.value("tick_rtt_us", 0.0));
    if (e.contains("cpu_ms_per_tick")) cpu_ms.push_back(e["cpu_ms_per_tick"].get<double>());
    if (e.contains("ctx_switches_per_tick")) {
      switches.push_back(e["ctx_switches_per_tick"].get<double>());
    }
  }
  nlohmann::json Medians() const {
    nlohmann::json j;
    if (!rtf.empty()) j["rtf"] = Median(rtf);
    j["rtf_whole"] = Median(rtf_whole);
    j["tick_rtt_us"] = Median(rtt_us);
    if (!startup_s.empty()) j["startup_s"] = Median(startup_s);
    if (!cpu_ms.empty()) j["cpu_ms_per_tick"] = Median(cpu_ms);
    if (!switches.empty()) j["ctx_switches_per_tick"] = Median(switches);
    j["failed"] = failed;
    return j;
  }
};

// One episode of this build: its figures, or nullopt when it failed.
std::optional<nlohmann::json> RunOne(const pe::launch::EpisodeRequest& request) {
  const ChildUsage before = Children();
  const pe::launch::EpisodeResult r = pe::launch::RunEpisode(request);
  const ChildUsage after = Children();
  if (!r.finished || r.outcome == "aborted") {
    std::cerr << "episode seed " << r.seed
              << " failed: " << (r.finished ? r.sim.value("reason", "") : r.failure) << "\n";
    return std::nullopt;
  }
  const double sim_s = r.sim.value("sim_time_s", 0.0);
  const double ticks = r.sim.value("ticks", 0.0);
  nlohmann::json e;
  e["seed"] = r.seed;
  e["outcome"] = r.outcome;
  e["sim_time_s"] = sim_s;
  e["ticks"] = ticks;
  e["wall_time_s"] = r.wall_time_s;
  e["rtf_whole"] = sim_s / r.wall_time_s;
  const double ticks_wall_s = r.sim.value("ticks_wall_s", 0.0);
  // The first frame's tick is start-up: the ticks after it are what the rtf counts.
  const double tick_s = ticks > 0 ? sim_s / ticks : 0.0;
  e["rtf"] = ticks_wall_s > 0 ? (sim_s - tick_s) / ticks_wall_s : sim_s / r.wall_time_s;
  e["startup_s"] = r.wall_time_s - ticks_wall_s;
  e["tick_rtt_us"] = ticks > 1 && ticks_wall_s > 0 ? 1e6 * ticks_wall_s / (ticks - 1) : 0.0;
  e["cpu_ms_per_tick"] = ticks > 0 ? 1e3 * (after.cpu_s - before.cpu_s) / ticks : 0.0;
  e["ctx_switches_per_tick"] = ticks > 0 ? (after.switches - before.switches) / ticks : 0.0;
  return e;
}

// One episode of the baseline build, through its own pe_bench_lockstep: its last JSON line.
std::optional<nlohmann::json> RunBaseline(const std::string& bin_dir,
                                          const std::vector<std::string>& args,
                                          const std::string& out_path) {
  std::vector<std::string> argv = {bin_dir + "/pe_bench_lockstep"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::optional<int> code;
  try {
    pe::launch::ChildProcess child(argv, out_path, out_path + ".err");
    code = child.Wait(std::chrono::minutes(15));
    if (!code) child.Stop(std::chrono::seconds(2));
  } catch (const std::runtime_error& e) {
    std::cerr << "baseline: " << argv[0] << " did not start: " << e.what() << "\n";
    return std::nullopt;
  }
  const std::string last = pe::launch::LastLine(pe::launch::ReadTextFile(out_path));
  try {
    nlohmann::json j = nlohmann::json::parse(last);
    if (code && *code == 0) return j;
  } catch (const nlohmann::json::exception&) {
  }
  std::cerr << "baseline episode failed (" << argv[0]
            << "): " << pe::launch::ReadTextFile(out_path + ".err") << "\n";
  return std::nullopt;
}

void Print(const char* who, const nlohmann::json& e) {
  std::cout << who << " seed " << e.value("seed", std::int64_t{0}) << ": "
            << e.value("outcome", "");
  if (!e.contains("startup_s")) {
    // An older build's benchmark: its one figure is the whole-episode rtf.
    std::cout << ", rtf (whole episode) " << e.value("rtf", 0.0) << std::endl;
    return;
  }
  std::cout << ", rtf " << e.value("rtf", 0.0) << " (whole " << e.value("rtf_whole", 0.0)
            << "), start-up " << e.value("startup_s", 0.0) << " s, tick rtt "
            << e.value("tick_rtt_us", 0.0) << " us, CPU " << e.value("cpu_ms_per_tick", 0.0)
            << " ms/tick, " << e.value("ctx_switches_per_tick", 0.0) << " switches/tick"
            << std::endl;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmark whole lockstep episodes: simulator and two agents over LCM"};
  std::string scenario = "maps/scenarios/arena_0pct.yaml";
  int episodes = 5;
  std::int64_t first_seed = 1;
  std::string pursuer_policy, evader_policy, baseline_bin;
  bool monitor = false;
  app.add_option("scenario", scenario, "Scenario YAML file")->capture_default_str();
  app.add_option("--episodes", episodes, "Number of episodes")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--first-seed", first_seed, "Seed of the first episode (then +1 each)")
      ->check(pe::SeedCheck())
      ->capture_default_str();
  const std::vector<std::string> policies = {"parked", "line", "circle"};
  app.add_option("--pursuer-policy", pursuer_policy,
                 "scripted pursuer instead of the intelligent one (it still senses and maps)")
      ->check(CLI::IsMember(policies));
  app.add_option("--evader-policy", evader_policy, "scripted evader (parked, line, circle)")
      ->check(CLI::IsMember(policies));
  app.add_flag("--monitor", monitor,
               "this build's episodes publish TRUTH, TELEMETRY and BELIEF (not passed to the "
               "baseline)");
  app.add_option("--baseline-bin", baseline_bin,
                 "bin folder of another build: its pe_bench_lockstep plays the same seeds, "
                 "alternating with this build's")
      ->check(CLI::ExistingDirectory);
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;
  if (!baseline_bin.empty() && !std::filesystem::exists(baseline_bin + "/pe_bench_lockstep")) {
    std::cerr << "pe_bench_lockstep: --baseline-bin " << baseline_bin
              << ": no pe_bench_lockstep there\n";
    return pe::kExitBadInput;
  }

  // The agents run the configurations the launcher writes (the agent's defaults, the scenario's
  // bodies and sensors): the pursuer's, printed before the episodes.
  std::string agent_settings;
  try {
    const pe::Scenario s = pe::LoadScenario(scenario);
    const pe::MapData map = pe::LoadMap(s.map_path);
    const pe::agent::AgentConfig pursuer = pe::launch::AgentConfigFor(
        s, s.robots[static_cast<std::size_t>(s.pursuer_index())], map.grid, first_seed);
    agent_settings = pe::agent::SettingValuesLine(pe::agent::SettingValues(pursuer));
    std::cout << "# agent settings: " << agent_settings << "; map " << s.map_path << std::endl;
  } catch (const pe::InputError& e) {
    std::cerr << "pe_bench_lockstep: " << e.what() << "\n";
    return pe::kExitBadInput;
  }

  const double load_before = LoadAverage();
  Series ours, base;
  const std::string tmp =
      std::filesystem::temp_directory_path() / ("pe_bench_lockstep_" + std::to_string(getpid()));
  try {
    for (int i = 0; i < episodes; ++i) {
      const std::int64_t seed = first_seed + i;
      pe::launch::EpisodeRequest request;
      request.scenario_path = scenario;
      request.seed = seed;
      request.monitor = monitor;
      if (!pursuer_policy.empty()) request.policy_by_role["pursuer"] = pursuer_policy;
      if (!evader_policy.empty()) request.policy_by_role["evader"] = evader_policy;
      const auto run_ours = [&] {
        if (const auto e = RunOne(request)) {
          ours.Add(*e);
          Print("this build", *e);
        } else {
          ++ours.failed;
        }
      };
      const auto run_base = [&] {
        std::vector<std::string> args = {scenario, "--episodes", "1", "--first-seed",
                                         std::to_string(seed)};
        if (!pursuer_policy.empty()) args.insert(args.end(), {"--pursuer-policy", pursuer_policy});
        if (!evader_policy.empty()) args.insert(args.end(), {"--evader-policy", evader_policy});
        if (auto e = RunBaseline(baseline_bin, args, tmp + ".out")) {
          (*e)["seed"] = seed;
          base.Add(*e);
          Print("baseline  ", *e);
        } else {
          ++base.failed;
        }
      };
      // Alternate which build goes first, so that a drift in load favours neither.
      if (baseline_bin.empty()) {
        run_ours();
      } else if (i % 2 == 0) {
        run_ours();
        run_base();
      } else {
        run_base();
        run_ours();
      }
    }
  } catch (const pe::InputError& e) {
    std::cerr << "pe_bench_lockstep: " << e.what() << "\n";
    return pe::kExitBadInput;
  }
  std::error_code ec;
  std::filesystem::remove(tmp + ".out", ec);
  std::filesystem::remove(tmp + ".out.err", ec);

  nlohmann::json out = ours.Medians();
  out["scenario"] = scenario;
  out["episodes"] = episodes;
  out["first_seed"] = first_seed;
  out["pursuer_policy"] = pursuer_policy.empty() ? "intelligent" : pursuer_policy;
  out["evader_policy"] = evader_policy.empty() ? "intelligent" : evader_policy;
  out["monitor"] = monitor;
  out["load_average"] = {load_before, LoadAverage()};
  out["agent_settings"] = agent_settings;
  if (!baseline_bin.empty()) {
    out["baseline"] = base.Medians();
    out["baseline"]["bin"] = baseline_bin;
    const bool split = !base.rtf.empty();
    const double b = split ? Median(base.rtf) : Median(base.rtf_whole);
    const double a = split ? Median(ours.rtf) : Median(ours.rtf_whole);
    out["rtf_ratio"] = b > 0 ? a / b : 0.0;
    out["rtf_ratio_of"] = split ? "rtf" : "rtf_whole";
  }
  std::cout << out.dump() << std::endl;
  return ours.failed == 0 && base.failed == 0 ? 0 : 1;
}
