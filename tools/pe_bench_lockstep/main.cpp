// pe_bench_lockstep [SCENARIO] [--episodes N]: plays whole lockstep episodes with all three
// processes over LCM and prints, per episode and as a last JSON line, the real-time factor
// (simulated seconds per wall second) and the tick round trip (wall time per lockstep tick: frames
// out, both agents' tasks, commands back, physics), medians over the episodes.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "tools/launch/episode.hpp"

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmark whole lockstep episodes: simulator and two agents over LCM"};
  std::string scenario = "maps/scenarios/arena_0pct.yaml";
  int episodes = 5;
  std::int64_t first_seed = 1;
  app.add_option("scenario", scenario, "Scenario YAML file")->capture_default_str();
  app.add_option("--episodes", episodes, "Number of episodes")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--first-seed", first_seed, "Seed of the first episode (then +1 each)")
      ->check(pe::SeedCheck())
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : pe::kExitBadInput;
  }

  std::vector<double> rtf, rtt_us;
  nlohmann::json settings;
  int failed = 0;
  try {
    for (int i = 0; i < episodes; ++i) {
      pe::launch::EpisodeRequest request;
      request.scenario_path = scenario;
      request.seed = first_seed + i;
      const pe::launch::EpisodeResult r = pe::launch::RunEpisode(request);
      if (!r.finished || r.outcome == "aborted") {
        ++failed;
        std::cerr << "episode seed " << first_seed + i
                  << " failed: " << (r.finished ? r.sim.value("reason", "") : r.failure) << "\n";
        continue;
      }
      const double sim_s = r.sim.value("sim_time_s", 0.0);
      rtf.push_back(sim_s / r.wall_time_s);
      const double ticks = r.sim.value("ticks", 0.0);
      rtt_us.push_back(ticks > 0 ? 1e6 * r.wall_time_s / ticks : 0.0);
      settings["tick_hz"] = sim_s > 0 ? ticks / sim_s : 0.0;
      std::cout << "seed " << r.seed << ": " << r.outcome << ", " << sim_s << " s simulated in "
                << r.wall_time_s << " s wall, rtf " << rtf.back() << ", tick rtt " << rtt_us.back()
                << " us" << std::endl;
    }
  } catch (const pe::InputError& e) {
    std::cerr << "pe_bench_lockstep: " << e.what() << "\n";
    return pe::kExitBadInput;
  }
  nlohmann::json out;
  out["rtf"] = Median(rtf);
  out["tick_rtt_us"] = Median(rtt_us);
  out["scenario"] = scenario;
  out["tick_hz"] = settings.value("tick_hz", 0.0);
  out["episodes"] = episodes;
  out["failed"] = failed;
  std::cout << out.dump() << std::endl;
  return failed == 0 ? 0 : 1;
}
