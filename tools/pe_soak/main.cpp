// pe_soak N [SCENARIO] [--first-seed S] [--sample-ms MS]
// Plays N lockstep episodes back to back (pe_sim + agents through RunEpisode), samples the
// memory (VmHWM/VmRSS) and open file descriptors of every process of each episode while it runs,
// and checks after each episode that no process of it is left. Prints one JSON line per episode
// and, as the last line, {"episodes", "aborted", "failed", "rss_growth_pct": {kind: %},
// "peak_rss_kb": {kind: kB}, "leaked_processes", "leaked_fds", ...}.

#include <unistd.h>
#include <optional>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <future>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "tools/launch/episode.hpp"
#include "tools/launch/lcm_port.hpp"
#include "tools/pe_soak/proc_scan.hpp"

namespace {

using Clock = std::chrono::steady_clock;
const char* const kKinds[] = {"pe_sim", "pe_agent"};

struct EpisodeSample {
  std::map<std::string, long> peak_rss_kb;  // kind -> largest VmHWM seen
  std::map<std::string, int> peak_fds;      // kind -> most open descriptors seen
};

double Mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double s = 0.0;
  for (std::size_t i = from; i < to; ++i) s += v[i];
  return to > from ? s / static_cast<double>(to - from) : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Soak test: N lockstep episodes back to back, with memory, descriptor and process checks"};
  int episodes = 10;
  std::string scenario = "maps/scenarios/arena_0pct.yaml";
  std::int64_t first_seed = 1;
  int sample_ms = 50;
  double timeout_s = 600.0;
  app.add_option("episodes", episodes, "Number of episodes")
      ->required()
      ->check(CLI::Range(1, 1000000));
  app.add_option("scenario", scenario, "Scenario YAML file")->capture_default_str();
  app.add_option("--first-seed", first_seed, "Seed of the first episode (then +1 each)")
      ->check(pe::SeedCheck())
      ->capture_default_str();
  app.add_option("--sample-ms", sample_ms, "Sampling period of /proc [ms]")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--timeout-s", timeout_s, "Wall-time limit of one episode [s]")
      ->check(CLI::Range(1.0, 86400.0))
      ->capture_default_str();
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;

  std::map<std::string, std::vector<double>> peaks;  // kind -> per-episode peak RSS
  int aborted = 0, failed = 0, leaked_processes = 0;
  std::map<std::string, long> overall_peak_kb;
  int fds_after_first = -1, fds_now = -1;
  const auto t0 = Clock::now();
  try {
    for (int i = 0; i < episodes; ++i) {
      pe::launch::EpisodeRequest request;
      request.scenario_path = scenario;
      request.seed = first_seed + i;
      request.lcm_url = pe::launch::FreshLcmUrl();
      request.wall_timeout_s = timeout_s;
      const std::string marker = request.lcm_url;
      auto running = std::async(std::launch::async, [&request] { return RunEpisode(request); });
      EpisodeSample sample;
      const auto sample_once = [&] {
        for (const pe::soak::ProcInfo& p : pe::soak::FindProcesses(marker)) {
          if (const auto m = pe::soak::ReadMemory(p.pid)) {
            long& peak = sample.peak_rss_kb[p.kind];
            peak = std::max(peak, m->hwm_kb);
          }
          int& fds = sample.peak_fds[p.kind];
          fds = std::max(fds, pe::soak::CountFds(p.pid));
        }
      };
      while (running.wait_for(std::chrono::milliseconds(sample_ms)) != std::future_status::ready) {
        sample_once();
      }
      const pe::launch::EpisodeResult r = running.get();
      // RunEpisode has waited for every child: anything still alive with this URL is a leak.
      const auto left = pe::soak::FindProcesses(marker);
      leaked_processes += static_cast<int>(left.size());
      for (const auto& p : left) std::cerr << "pe_soak: left behind: " << p.cmdline << "\n";
      if (!r.finished) {
        ++failed;
        std::cerr << "pe_soak: episode seed " << *request.seed << " failed: " << r.failure << "\n";
      } else if (r.outcome == "aborted") {
        ++aborted;
      }
      fds_now = pe::soak::CountFds(getpid());
      if (i == 0) fds_after_first = fds_now;
      for (const char* kind : kKinds) {
        const long kb = sample.peak_rss_kb.count(kind) ? sample.peak_rss_kb[kind] : 0;
        peaks[kind].push_back(static_cast<double>(kb));
        overall_peak_kb[kind] = std::max(overall_peak_kb[kind], kb);
      }
      nlohmann::json line = {{"episode", i + 1},
                             {"seed", *request.seed},
                             {"outcome", r.finished ? r.outcome : "failed"},
                             {"wall_time_s", r.wall_time_s},
                             {"peak_rss_kb", sample.peak_rss_kb},
                             {"peak_fds", sample.peak_fds},
                             {"soak_fds", fds_now},
                             {"left_behind", left.size()}};
      std::cout << line.dump() << std::endl;
    }
  } catch (const pe::InputError& e) {
    std::cerr << "pe_soak: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_soak: " << e.what() << "\n";
    return 1;
  }

  // Growth: mean peak RSS of the last tenth of the episodes against the first tenth.
  const std::size_t n = static_cast<std::size_t>(episodes);
  const std::size_t tenth = std::max<std::size_t>(1, n / 10);
  nlohmann::json growth = nlohmann::json::object();
  for (const char* kind : kKinds) {
    const double first = Mean(peaks[kind], 0, tenth);
    const double last = Mean(peaks[kind], n - tenth, n);
    growth[kind] = first > 0.0 ? 100.0 * (last - first) / first : 0.0;
  }
  const nlohmann::json summary = {
      {"episodes", episodes},
      {"aborted", aborted},
      {"failed", failed},
      {"rss_growth_pct", growth},
      {"peak_rss_kb", overall_peak_kb},
      {"leaked_processes", leaked_processes},
      {"leaked_fds", std::max(0, fds_now - fds_after_first)},
      {"soak_fds_after_first", fds_after_first},
      {"soak_fds_at_end", fds_now},
      {"wall_time_s", std::chrono::duration<double>(Clock::now() - t0).count()},
      {"scenario", scenario},
      {"first_seed", first_seed}};
  std::cout << summary.dump() << std::endl;
  return 0;
}
