// pe_run SCENARIO [--seed N] [--mode lockstep|realtime] [--log FILE] ...
// Starts pe_sim, one pe_agent per robot and (with --log) lcm-logger on a fresh LCM URL, waits for
// the episode's end, ends every process it started (also on Ctrl-C), and prints one JSON line.

#include <signal.h>
#include <optional>

#include <CLI/CLI.hpp>
#include <atomic>
#include <filesystem>
#include <iostream>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "tools/launch/agent_configs.hpp"
#include "tools/launch/episode.hpp"

namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM; the runner ends the episode

void OnSignal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run one pursuit-evasion episode: simulator and agents over LCM"};
  pe::launch::EpisodeRequest request;
  std::int64_t seed = 0;
  std::string write_configs_dir;
  std::string pursuer_policy, evader_policy;
  std::vector<std::string> overrides;
  app.add_option("scenario", request.scenario_path, "Scenario YAML file")->required();
  auto* seed_opt = app.add_option("--seed", seed, "Episode seed (default: the scenario's)")
                       ->check(pe::SeedCheck());
  app.add_option("--mode", request.mode, "Clock mode")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--speed", request.speed, "Real-time speed factor")
      ->check(CLI::Range(0.01, 1000.0))
      ->capture_default_str();
  app.add_option("--log", request.log_path, "Record every channel to this LCM log file");
  app.add_option("--logger", request.logger,
                 "Recorder for --log: pe_log (lossless) or lcm-logger (drops under load)")
      ->check(CLI::IsMember({"pe_log", "lcm-logger"}))
      ->capture_default_str();
  app.add_option("--lcm-url", request.lcm_url, "LCM URL (default: a fresh port, ttl=0)");
  app.add_flag("--monitor", request.monitor,
               "pe_sim and the agents publish TRUTH, TELEMETRY_<ID> and BELIEF_<ID> (for a live "
               "pe_view on --lcm-url); --log turns it on");
  app.add_option("--work-dir", request.work_dir, "Keep configurations and process output here");
  app.add_flag("--record", request.record,
               "With --work-dir: pe_sim writes truth.csv and each agent summary_<ID>.json there");
  app.add_option("--write-configs", write_configs_dir,
                 "Only write the agents' configuration files into this folder, and exit");
  app.add_option("--pursuer-policy", pursuer_policy, "Scripted pursuer policy")
      ->check(CLI::IsMember({"parked", "line", "circle"}));
  app.add_option("--evader-policy", evader_policy, "Scripted evader policy")
      ->check(CLI::IsMember({"parked", "line", "circle"}));
  app.add_option("--sim-arg", request.sim_args,
                 "Extra pe_sim flag, e.g. --sim-arg=--test-drop-frames --sim-arg=0.1 (repeatable)")
      ->allow_extra_args(false);
  app.add_option("--set", overrides, "Agent setting override, section.key=value (repeatable)");
  app.add_option("--timeout-s", request.wall_timeout_s, "Wall-time limit for the whole episode")
      ->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;
  if (*seed_opt) request.seed = seed;
  if (request.record && request.work_dir.empty()) {
    std::cerr << "pe_run: --record: needs --work-dir (the folder that keeps the records)\n";
    return pe::kExitBadInput;
  }
  if (!pursuer_policy.empty()) request.policy_by_role["pursuer"] = pursuer_policy;
  if (!evader_policy.empty()) request.policy_by_role["evader"] = evader_policy;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "pe_run: --set " << o << ": expected section.key=value\n";
      return pe::kExitBadInput;
    }
    request.agent_overrides[o.substr(0, eq)] = o.substr(eq + 1);
  }

  try {
    if (!write_configs_dir.empty()) {
      std::filesystem::create_directories(write_configs_dir);
      const auto written = pe::launch::WriteAgentConfigs(
          request.scenario_path, request.seed,
          pe::launch::OverridesForMode(request.agent_overrides, request.mode), write_configs_dir);
      for (const auto& a : written.agents) {
        std::cout << "pe_agent --role " << a.role << " --id " << a.id << " --config " << a.path
                  << "\n";
      }
      return 0;
    }
    signal(SIGINT, OnSignal);
    signal(SIGTERM, OnSignal);
    request.stop = &g_stop;
    const pe::launch::EpisodeResult result = pe::launch::RunEpisode(request);
    std::cout << result.Summary().dump() << std::endl;
    if (!result.finished) {
      std::cerr << "pe_run: " << result.failure << " (process output kept in " << result.work_dir
                << ")\n";
      return 1;
    }
    if (g_stop) return 130;
    return result.outcome == "aborted" ? 3 : 0;
  } catch (const pe::InputError& e) {
    std::cerr << "pe_run: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_run: " << e.what() << "\n";
    return 1;
  }
}
