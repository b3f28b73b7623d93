// pe_bench_chase [--cells A,B | --required] [--episodes N] [--first-seed S] [--time-limit-s T]
//                [-j N] [--out DIR] [--maps DIR] [--list]
// A benchmark of pursuit itself: both robots start in each other's sight at a set distance,
// facing each other (drawn from the episode seed on the true map), and every variant of a cell
// plays the same seeds from the same starts. Each episode is a real lockstep episode (pe_sim +
// two pe_agent processes on an LCM URL of their own). Prints one JSON line per cell (capture rate
// with its 95 % Wilson interval, median time to capture, fraction of time in sight) and one per
// paired comparison (exact McNemar p); writes results.md, cells.jsonl and episodes.csv to --out.
// Exit 0; 1 when an episode failed or was aborted (left out of every rate); 2 for bad input.

#include <signal.h>
#include <optional>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "common/cli_checks.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tools/launch/child_process.hpp"
#include "tools/launch/episode.hpp"
#include "tools/pe_bench_chase/cells.hpp"
#include "tools/pe_bench_chase/starts.hpp"
#include "tools/pe_experiment/episode_record.hpp"
#include "tools/pe_experiment/parallel.hpp"
#include "tools/pe_experiment/stats.hpp"

namespace {

namespace fs = std::filesystem;
using pe::bench_chase::CellSpec;
using pe::bench_chase::ChaseStart;

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

constexpr double kIn = pe::kMetresPerInch;

struct MapWorld {
  pe::Scenario base;
  pe::MapData map;
  std::unique_ptr<pe::bench_chase::StartSampler> sampler;
};

struct Job {
  std::size_t cell = 0;
  long long seed = 0;
  ChaseStart start;
  double distance_in = 0.0;
};

struct Played {
  bool valid = false;   // finished, not aborted
  std::string outcome;  // pursuer_won | evader_won | timeout | aborted | failed
  std::string reason;
  double sim_time_s = 0.0;
  double in_sight_fraction = 0.0;
};

std::string DefaultMapsDir() {
  for (const fs::path& p : {fs::path("maps"), fs::path(pe::launch::ExecutableDir()) /
                                                  "../share/pursuit_evasion/maps"}) {
    if (fs::exists(p / "scenarios")) return p.string();
  }
  return "maps";
}

// The episode's scenario: the base scenario with this start, goal, speeds, intent and limit.
pe::Scenario EpisodeScenario(const MapWorld& w, const CellSpec& cell, const Job& job,
                             double time_limit_s) {
  pe::Scenario s = w.base;
  s.seed = static_cast<std::uint64_t>(job.seed);
  s.time_limit_s = time_limit_s;
  s.intent = cell.intent == "survive" ? pe::EvaderIntent::kSurvive : pe::EvaderIntent::kGoal;
  s.goal.position = job.start.goal;
  pe::RobotSpec& p = s.robots[static_cast<std::size_t>(s.pursuer_index())];
  pe::RobotSpec& e = s.robots[static_cast<std::size_t>(s.first_evader_index())];
  p.start = job.start.pursuer;
  e.start = job.start.evader;
  p.max_wheel_speed_mps = cell.pursuer_speed_in_s() * kIn;
  e.max_wheel_speed_mps = cell.evader_speed_in_s() * kIn;
  return s;
}

Played Play(const MapWorld& w, const CellSpec& cell, const Job& job, double time_limit_s,
            const std::string& work_dir) {
  fs::create_directories(work_dir);
  const pe::Scenario s = EpisodeScenario(w, cell, job, time_limit_s);
  const std::string scenario_path = work_dir + "/scenario.yaml";
  std::ofstream(scenario_path) << pe::ScenarioToYaml(s);
  pe::launch::EpisodeRequest request;
  request.scenario_path = scenario_path;
  request.seed = job.seed;
  request.work_dir = work_dir;
  request.keep_work_dir = true;
  request.record = true;
  request.agent_overrides = cell.AgentOverrides();
  request.policy_by_role = cell.Policies();
  request.stop = &g_stop;
  const pe::launch::EpisodeResult r = pe::launch::RunEpisode(request);
  Played out;
  out.outcome = r.finished ? r.outcome : "failed";
  out.reason = r.finished ? r.sim.value("reason", "") : r.failure;
  out.valid = r.finished && r.outcome != "aborted";
  out.sim_time_s = r.sim.value("sim_time_s", 0.0);
  // Time in sight, from ground truth: within vision range and an unobstructed line between the
  // centroids on the true map, tick by tick.
  pe::experiment::EpisodeRecord rec;
  const std::string& pid = s.robots[static_cast<std::size_t>(s.pursuer_index())].id;
  const std::string& eid = s.robots[static_cast<std::size_t>(s.first_evader_index())].id;
  pe::experiment::ReadTruthCsv(work_dir + "/truth.csv", pid, eid, rec);
  int seen = 0;
  for (std::size_t i = 0; i < rec.pursuer_path.size(); ++i) {
    const pe::Vec2 a = rec.pursuer_path[i].p;
    const pe::Vec2 b = rec.evader_path[i].p;
    seen += (a - b).norm() <= s.sensors.vision_range_m && w.sampler->InSight(a, b);
  }
  out.in_sight_fraction =
      rec.pursuer_path.empty() ? 0.0 : static_cast<double>(seen) / rec.pursuer_path.size();
  if (out.valid) fs::remove_all(work_dir);  // a failed episode keeps its output
  return out;
}

std::string Fingerprint(const std::vector<const Job*>& jobs) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const Job* j : jobs) {
    std::ostringstream t;
    t << std::setprecision(17) << j->seed << " " << j->start.pursuer.x << " " << j->start.pursuer.y
      << " " << j->start.pursuer.theta << " " << j->start.evader.x << " " << j->start.evader.y
      << " " << j->start.evader.theta << " " << j->start.goal.x() << " " << j->start.goal.y()
      << ";";
    for (const char c : t.str()) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  }
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << h;
  return hex.str();
}

nlohmann::json Rounded(double v, int digits = 4) {
  if (!std::isfinite(v)) return nullptr;
  const double f = std::pow(10.0, digits);
  return std::round(v * f) / f;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Benchmark pursuit: capture rate from starts in sight, ours against baselines"};
  std::string cells_arg;
  bool required = false, list = false;
  int episodes = 100;
  long long first_seed = 1;
  double time_limit_s = 60.0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out_dir = "out/bench_chase";
  std::string maps_dir = DefaultMapsDir();
  app.add_option("--cells", cells_arg, "Cells by name, comma-separated (see --list)");
  app.add_flag("--required", required, "The required set (the default when --cells is absent)");
  app.add_flag("--list", list, "List every cell name (required ones marked) and exit");
  app.add_option("--episodes", episodes, "Episodes per cell")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--first-seed", first_seed, "First episode seed")
      ->check(CLI::Range(0LL, 1LL << 62))
      ->capture_default_str();
  app.add_option("--time-limit-s", time_limit_s, "Episode time limit [s]")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  app.add_option("-j,--jobs", jobs, "Episodes in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--out", out_dir, "Output folder")->capture_default_str();
  app.add_option("--maps", maps_dir, "Maps folder (holding scenarios/)")->capture_default_str();
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;

  std::vector<CellSpec> cells;
  if (list) {
    std::vector<std::string> req;
    for (const CellSpec& c : pe::bench_chase::RequiredCells()) req.push_back(c.Name());
    for (const std::string& n : pe::bench_chase::AllCellNames()) {
      const bool r = std::find(req.begin(), req.end(), n) != req.end();
      std::cout << n << (r ? "  (required)" : "") << "\n";
    }
    return 0;
  }
  if (!cells_arg.empty() && required) {
    std::cerr << "pe_bench_chase: --cells and --required: give one of them\n";
    return pe::kExitBadInput;
  }
  if (cells_arg.empty()) {
    cells = pe::bench_chase::RequiredCells();
  } else {
    std::stringstream ss(cells_arg);
    std::string name;
    while (std::getline(ss, name, ',')) {
      const std::optional<CellSpec> c = pe::bench_chase::ParseCell(name);
      if (!c) {
        std::cerr << "pe_bench_chase: --cells: unknown cell '" << name << "' (see --list)\n";
        return pe::kExitBadInput;
      }
      cells.push_back(*c);
    }
  }

  try {
    // One true map, base scenario and start sampler per map.
    std::map<std::string, MapWorld> worlds;
    for (const CellSpec& c : cells) {
      if (worlds.count(c.map)) continue;
      const std::string base =
          (fs::path(maps_dir) / "scenarios" / fs::path(c.BaseScenario()).filename()).string();
      if (!fs::exists(base)) throw pe::InputError("--maps " + maps_dir + ": no " + base);
      MapWorld& w = worlds[c.map];
      w.base = pe::LoadScenario(base);
      w.map = pe::LoadMap(w.base.map_path);
      pe::bench_chase::StartRules rules;
      rules.robot = w.base.robots[static_cast<std::size_t>(w.base.first_evader_index())].shape;
      w.sampler = std::make_unique<pe::bench_chase::StartSampler>(w.map.grid, rules);
    }
    // Starts are drawn once per (map, seed, distance) and shared by every variant.
    std::map<std::tuple<std::string, long long, long>, ChaseStart> starts;
    std::vector<Job> queue;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      const CellSpec& c = cells[k];
      for (long long seed = first_seed; seed < first_seed + episodes; ++seed) {
        const double d_in = c.DistanceIn(seed);
        const auto key = std::make_tuple(c.map, seed, std::lround(d_in));
        if (!starts.count(key)) {
          const auto s =
              worlds[c.map].sampler->Sample(static_cast<std::uint64_t>(seed), d_in * kIn);
          if (!s) {
            throw std::runtime_error("no start at " + std::to_string(d_in) + " in on " + c.map +
                                     " for seed " + std::to_string(seed));
          }
          starts[key] = *s;
        }
        queue.push_back({k, seed, starts[key], d_in});
      }
    }

    fs::create_directories(out_dir);
    const std::string work_root = out_dir + "/work";
    std::vector<Played> played(queue.size());
    std::mutex progress_mutex;
    int done = 0;
    signal(SIGINT, OnSignal);
    signal(SIGTERM, OnSignal);
    const auto t0 = std::chrono::steady_clock::now();
    pe::experiment::ParallelFor(
        queue.size(), jobs,
        [&](std::size_t k) {
          const Job& j = queue[k];
          const CellSpec& c = cells[j.cell];
          played[k] = Play(worlds[c.map], c, j, time_limit_s,
                           work_root + "/" + c.Name() + "_" + std::to_string(j.seed));
          std::lock_guard<std::mutex> lock(progress_mutex);
          ++done;
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::cerr << "\r[" << done << "/" << queue.size() << "] " << static_cast<int>(elapsed)
                    << " s elapsed, about "
                    << static_cast<int>(elapsed / done * (queue.size() - done)) << " s left   "
                    << std::flush;
        },
        &g_stop);
    std::cerr << "\n";
    if (g_stop) {
      std::cerr << "pe_bench_chase: interrupted after " << done << " episodes; nothing written\n";
      return 130;
    }
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    // Per cell: the jobs in seed order.
    std::vector<std::vector<std::size_t>> by_cell(cells.size());
    for (std::size_t k = 0; k < queue.size(); ++k) by_cell[queue[k].cell].push_back(k);

    std::vector<nlohmann::json> lines;
    std::ostringstream md;
    md << "# pe_bench_chase\n\n"
       << "Seeds " << first_seed << "-" << first_seed + episodes - 1 << ", time limit "
       << time_limit_s << " s, evader 30 in/s, vision 240 in; " << queue.size() << " episodes in "
       << std::fixed << std::setprecision(0) << wall_s << " s with -j " << jobs << ".\n\n"
       << "| cell | episodes | capture rate [95 % CI] | median time to capture (s) | time in "
          "sight | outcomes |\n| --- | --- | --- | --- | --- | --- |\n";
    int failed_total = 0;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const CellSpec& cell = cells[c];
      int finished = 0, captures = 0;
      std::map<std::string, int> outcomes;
      std::vector<double> capture_times;
      double sight_sum = 0.0;
      std::vector<const Job*> js;
      for (const std::size_t k : by_cell[c]) {
        const Played& p = played[k];
        js.push_back(&queue[k]);
        ++outcomes[p.outcome];
        failed_total += !p.valid;
        if (!p.valid) continue;
        ++finished;
        sight_sum += p.in_sight_fraction;
        if (p.outcome == "pursuer_won") {
          ++captures;
          capture_times.push_back(p.sim_time_s);
        }
      }
      const pe::experiment::Interval ci = pe::experiment::WilsonInterval(captures, finished);
      const double median_s = pe::experiment::Median(capture_times);
      const double sight = finished ? sight_sum / finished : std::nan("");
      nlohmann::json j;
      j["type"] = "cell";
      j["cell"] = cell.Name();
      j["map"] = cell.map;
      j["scenario_base"] = cell.BaseScenario();
      j["intent"] = cell.intent;
      j["evader"] = cell.evader;
      j["pursuer"] = cell.pursuer;
      j["pursuer_advantage_pct"] = cell.advantage_pct;
      j["pursuer_speed_in_s"] = cell.pursuer_speed_in_s();
      j["evader_speed_in_s"] = cell.evader_speed_in_s();
      j["distances_in"] = cell.distances_in;
      j["time_limit_s"] = time_limit_s;
      j["vision_range_in"] = Rounded(worlds[cell.map].base.sensors.vision_range_m / kIn, 3);
      j["first_seed"] = first_seed;
      j["last_seed"] = first_seed + episodes - 1;
      j["episodes"] = episodes;
      j["finished"] = finished;
      j["captures"] = captures;
      j["capture_rate"] = Rounded(ci.value);
      j["capture_rate_ci95"] = {Rounded(ci.low), Rounded(ci.high)};
      j["median_time_to_capture_s"] = Rounded(median_s, 2);
      j["in_sight_fraction"] = Rounded(sight);
      j["outcomes"] = outcomes;
      j["starts_fingerprint"] = Fingerprint(js);
      lines.push_back(j);
      std::ostringstream row;
      row << std::fixed << std::setprecision(2) << "| " << cell.Name() << " | " << finished << "/"
          << episodes << " | " << ci.value << " [" << ci.low << ", " << ci.high << "] | ";
      if (std::isfinite(median_s)) {
        row << std::setprecision(1) << median_s;
      } else {
        row << "-";
      }
      row << " | " << std::setprecision(2) << (finished ? sight : 0.0) << " | ";
      bool first = true;
      for (const auto& [o, n] : outcomes) {
        row << (first ? "" : ", ") << o << " " << n;
        first = false;
      }
      md << row.str() << " |\n";
    }

    const std::vector<pe::bench_chase::Comparison> comps = pe::bench_chase::Comparisons(cells);
    if (!comps.empty()) {
      md << "\nPaired on the same seeds and starts (exact McNemar, two-sided):\n\n"
         << "| A | B | both caught | only A | only B | neither | p |\n"
         << "| --- | --- | --- | --- | --- | --- | --- |\n";
    }
    for (const auto& cmp : comps) {
      int both = 0, only_a = 0, only_b = 0, neither = 0;
      for (std::size_t i = 0; i < by_cell[cmp.a].size() && i < by_cell[cmp.b].size(); ++i) {
        const Played& a = played[by_cell[cmp.a][i]];
        const Played& b = played[by_cell[cmp.b][i]];
        if (!a.valid || !b.valid) continue;
        const bool ca = a.outcome == "pursuer_won";
        const bool cb = b.outcome == "pursuer_won";
        both += ca && cb;
        only_a += ca && !cb;
        only_b += !ca && cb;
        neither += !ca && !cb;
      }
      const double p = pe::experiment::McNemarExactP(only_a, only_b);
      nlohmann::json j;
      j["type"] = "comparison";
      j["a"] = cells[cmp.a].Name();
      j["b"] = cells[cmp.b].Name();
      j["pairs"] = both + only_a + only_b + neither;
      j["both_captured"] = both;
      j["only_a_captured"] = only_a;
      j["only_b_captured"] = only_b;
      j["neither_captured"] = neither;
      j["mcnemar_p"] = Rounded(p, 6);
      lines.push_back(j);
      std::ostringstream row;
      row << "| " << cells[cmp.a].Name() << " | " << cells[cmp.b].Name() << " | " << both << " | "
          << only_a << " | " << only_b << " | " << neither << " | " << std::setprecision(3) << p
          << " |\n";
      md << row.str();
    }

    std::ofstream jsonl(out_dir + "/cells.jsonl");
    for (const nlohmann::json& j : lines) {
      std::cout << j.dump() << "\n";
      jsonl << j.dump() << "\n";
    }
    std::ofstream(out_dir + "/results.md") << md.str();
    std::ofstream csv(out_dir + "/episodes.csv");
    csv << "cell,seed,distance_in,pursuer_x_m,pursuer_y_m,pursuer_theta_rad,evader_x_m,evader_y_m,"
           "evader_theta_rad,goal_x_m,goal_y_m,outcome,sim_time_s,in_sight_fraction,reason\n";
    csv << std::setprecision(10);
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const Job& j = queue[k];
      const Played& p = played[k];
      std::string reason = p.reason;
      std::replace(reason.begin(), reason.end(), ',', ';');
      csv << cells[j.cell].Name() << "," << j.seed << "," << j.distance_in << ","
          << j.start.pursuer.x << "," << j.start.pursuer.y << "," << j.start.pursuer.theta << ","
          << j.start.evader.x << "," << j.start.evader.y << "," << j.start.evader.theta << ","
          << j.start.goal.x() << "," << j.start.goal.y() << "," << p.outcome << "," << p.sim_time_s
          << "," << p.in_sight_fraction << "," << reason << "\n";
    }
    if (failed_total == 0) fs::remove_all(work_root);
    std::cerr << "pe_bench_chase: wrote " << out_dir << "/ (results.md, cells.jsonl, episodes.csv)";
    if (failed_total > 0) {
      std::cerr << "; " << failed_total << " episodes failed or aborted (kept in " << work_root
                << ")";
    }
    std::cerr << "\n";
    return failed_total > 0 ? 1 : 0;
  } catch (const pe::InputError& e) {
    std::cerr << "pe_bench_chase: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_bench_chase: " << e.what() << "\n";
    return 1;
  }
}
