// pe_experiment [EXPERIMENT.yaml] [-j N] [--out DIR] [--episodes N] [--first-seed S]
// [--no-prediction] ... Plays scenarios x episodes, each a real episode (pe_sim + two pe_agent
// processes over LCM in lockstep, on an LCM URL of its own), in parallel, and writes Table I, Fig.
// 5, Fig. 6 and episodes.csv into the output folder.

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>

#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tools/launch/child_process.hpp"
#include "tools/launch/episode.hpp"
#include "tools/pe_experiment/episode_record.hpp"
#include "tools/pe_experiment/experiment_config.hpp"
#include "tools/pe_experiment/figures.hpp"
#include "tools/pe_experiment/parallel.hpp"
#include "tools/pe_experiment/report.hpp"

namespace {

namespace fs = std::filesystem;
using pe::experiment::EpisodeRecord;

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

struct Job {
  int scenario_index = 0;
  std::int64_t seed = 0;
};

// Where episodes run and what every one of them gets.
struct Setup {
  std::string work_root;    // one folder per running episode
  std::string failed_root;  // failed episodes' folders end here
  std::vector<std::string> sim_args;
};

EpisodeRecord PlayEpisode(const pe::experiment::ExperimentConfig& config, const Job& job,
                          const pe::Scenario& scenario, const Setup& setup) {
  const auto& entry = config.scenarios[job.scenario_index];
  pe::launch::EpisodeRequest request;
  request.scenario_path = entry.file;
  request.seed = job.seed;
  request.agent_overrides = config.AgentOverrides();
  request.work_dir = setup.work_root + "/" + entry.name + "_" + std::to_string(job.seed);
  request.sim_args = setup.sim_args;
  request.record = true;
  request.stop = &g_stop;
  const pe::launch::EpisodeResult r = pe::launch::RunEpisode(request);

  EpisodeRecord rec;
  rec.scenario = entry.name;
  rec.scenario_index = job.scenario_index;
  rec.seed = job.seed;
  rec.wall_time_s = r.wall_time_s;
  rec.outcome = r.finished ? r.outcome : "failed";
  // A simulator that died printed nothing: its result is not an object, and json::value() on it
  // would throw inside the worker thread and end the whole run.
  const nlohmann::json sim = r.sim.is_object() ? r.sim : nlohmann::json::object();
  rec.reason = r.finished ? sim.value("reason", "") : r.failure;
  rec.sim_time_s = sim.value("sim_time_s", 0.0);
  rec.evader_goal_distance_in = sim.value("evader_goal_distance_in", 0.0);
  rec.pursuer_evader_distance_in = sim.value("pursuer_evader_distance_in", 0.0);
  const std::string& pid = scenario.robots[scenario.pursuer_index()].id;
  const std::string& eid = scenario.robots[scenario.first_evader_index()].id;
  pe::experiment::ReadTruthCsv(request.work_dir + "/truth.csv", pid, eid, rec);
  rec.pursuer = pe::experiment::ReadAgentSummary(request.work_dir + "/summary_" + pid + ".json");
  rec.evader = pe::experiment::ReadAgentSummary(request.work_dir + "/summary_" + eid + ".json");
  pe::experiment::ComputeMotion(scenario.robots[scenario.pursuer_index()].max_wheel_speed_mps,
                                scenario.robots[scenario.first_evader_index()].max_wheel_speed_mps,
                                rec);
  if (r.finished) {
    fs::remove_all(request.work_dir);
  } else {
    // A failed episode keeps its output (configs, process output, what was recorded) where the
    // user finds it: <out>/failed/<scenario>_<seed>/.
    const fs::path kept = fs::path(setup.failed_root) / fs::path(request.work_dir).filename();
    std::error_code ec;
    fs::create_directories(setup.failed_root, ec);
    fs::remove_all(kept, ec);
    fs::rename(request.work_dir, kept, ec);
    rec.reason += " (output kept in " + (ec ? request.work_dir : kept.string()) + ")";
  }
  return rec;
}

std::string DefaultExperiment() {
  for (const fs::path& p : {fs::path("maps/experiments/paper.yaml"),
                            fs::path(pe::launch::ExecutableDir()) /
                                "../share/pursuit_evasion/maps/experiments/paper.yaml"}) {
    if (fs::exists(p)) return p.string();
  }
  return "maps/experiments/paper.yaml";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Reproduce the paper's experiments: Table I, Fig. 5, Fig. 6"};
  std::string experiment_path = DefaultExperiment();
  std::string out_dir = "out/experiment";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int episodes = 0;
  std::int64_t first_seed = -1;
  bool no_prediction = false, no_smart_seeding = false, no_flee = false;
  std::vector<std::string> sets;
  app.add_option("experiment", experiment_path, "Experiment YAML file")->capture_default_str();
  app.add_option("-j,--jobs", jobs, "Episodes in parallel")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--out", out_dir, "Output folder")->capture_default_str();
  app.add_option("--episodes", episodes, "Episodes per scenario (default: the file's)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--first-seed", first_seed,
                 "First episode seed (default: the file's); the held-out range is "
                 "maps/experiments/README.md's")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1} << 30));
  app.add_option("--set", sets, "Agent setting for every episode, section.key=value (repeatable)");
  app.add_flag("--no-prediction", no_prediction, "Ablation: the pursuer does not predict");
  app.add_flag("--no-smart-seeding", no_smart_seeding, "Ablation: no seeding at the last sighting");
  app.add_flag("--no-flee", no_flee, "Ablation: the evader never flees");
  std::vector<std::string> sim_args;
  app.add_option("--sim-arg", sim_args,
                 "Extra pe_sim flag for every episode, e.g. --sim-arg=--test-crash-at-tick "
                 "--sim-arg=100 (repeatable)")
      ->allow_extra_args(false);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : pe::kExitBadInput;
  }

  try {
    pe::experiment::ExperimentConfig config = pe::experiment::LoadExperimentConfig(experiment_path);
    if (episodes > 0) config.episodes = episodes;
    if (first_seed >= 0) config.first_seed = first_seed;
    for (const std::string& kv : sets) {
      const std::size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw pe::InputError("--set " + kv + ": expected section.key=value");
      }
      config.agent_settings[kv.substr(0, eq)] = kv.substr(eq + 1);
    }
    if (no_prediction) config.prediction = false;
    if (no_smart_seeding) config.smart_seeding = false;
    if (no_flee) config.flee = false;
    std::vector<pe::Scenario> scenarios;
    std::vector<pe::MapData> maps;
    for (const auto& e : config.scenarios) {
      scenarios.push_back(pe::LoadScenario(e.file));
      maps.push_back(pe::LoadMap(scenarios.back().map_path));
      pe::CheckScenarioOnMap(scenarios.back(), maps.back().grid);
    }
    fs::create_directories(out_dir);
    const Setup setup{out_dir + "/episodes_work", out_dir + "/failed", sim_args};
    const std::string& work_root = setup.work_root;
    const std::string& failed_root = setup.failed_root;
    fs::remove_all(failed_root);  // a previous run's
    fs::create_directories(work_root);

    std::vector<Job> queue;
    for (int s = 0; s < static_cast<int>(config.scenarios.size()); ++s) {
      for (int i = 0; i < config.episodes; ++i) queue.push_back({s, config.first_seed + i});
    }
    std::vector<EpisodeRecord> records(queue.size());
    std::mutex progress_mutex;
    int done = 0, evader_wins = 0, pursuer_wins = 0, other = 0;
    signal(SIGINT, OnSignal);
    signal(SIGTERM, OnSignal);
    const auto t0 = std::chrono::steady_clock::now();
    pe::experiment::ParallelFor(
        queue.size(), jobs,
        [&](std::size_t k) {
          records[k] = PlayEpisode(config, queue[k], scenarios[queue[k].scenario_index], setup);
          std::lock_guard<std::mutex> lock(progress_mutex);
          ++done;
          evader_wins += records[k].outcome == "evader_won";
          pursuer_wins += records[k].outcome == "pursuer_won";
          other += records[k].outcome != "evader_won" && records[k].outcome != "pursuer_won";
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double left = elapsed / done * (queue.size() - done);
          std::cerr << "\r[" << done << "/" << queue.size() << "] evader " << evader_wins
                    << ", pursuer " << pursuer_wins << ", other " << other << "; "
                    << static_cast<int>(elapsed) << " s elapsed, about " << static_cast<int>(left)
                    << " s left   " << std::flush;
        },
        &g_stop);
    std::cerr << "\n";
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (g_stop) {
      std::cerr << "pe_experiment: interrupted after " << done << " episodes; nothing written\n";
      return 130;
    }
    fs::remove_all(work_root);  // failed episodes' folders were moved to failed_root
    pe::experiment::WriteEpisodesCsv(records, out_dir + "/episodes.csv");
    const std::string md = pe::experiment::WriteTable1(config, records, out_dir, wall_s);
    for (std::size_t s = 0; s < config.scenarios.size(); ++s) {
      pe::experiment::DrawPathsFigure(maps[s], scenarios[s], records, config.scenarios[s].name,
                                      out_dir + "/fig5_paths_" + config.scenarios[s].name + ".png");
    }
    pe::experiment::DrawBehaviourFigure(config, records, out_dir + "/fig6_behaviours.png");
    std::cout << md << "\nWrote " << out_dir
              << "/ (table1.md/.csv/.json, episodes.csv, fig5_paths_*"
              << ".png, fig6_behaviours.png) in " << wall_s << " s of wall time with -j " << jobs
              << ".\n";
    const auto failed = std::count_if(records.begin(), records.end(),
                                      [](const EpisodeRecord& r) { return r.outcome == "failed"; });
    if (failed > 0) {
      std::cerr << "pe_experiment: " << failed << " of " << records.size()
                << " episodes failed (outcome 'failed' in episodes.csv, with the reason); their "
                   "output is in "
                << failed_root << "/\n";
      return 1;
    }
    return 0;
  } catch (const pe::InputError& e) {
    std::cerr << "pe_experiment: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_experiment: " << e.what() << "\n";
    return 1;
  }
}
