// pe_experiment [EXPERIMENT.yaml] [-j N] [--out DIR] [--episodes N] [--first-seed S]
// [--no-prediction] ... [--resume] [--shard I/N]: plays scenarios x episodes, each a real episode
// (pe_sim + two pe_agent processes over LCM in lockstep, on an LCM URL of its own), in parallel,
// journals each finished episode at once (journal.hpp), and writes Table I, Fig. 5, Fig. 6 and
// episodes.csv into the output folder.
// pe_experiment merge DIR... --out DIR: the same outputs from several shards' journals.
// pe_experiment ... --emit slurm|parallel --shards N: scripts that run the shards on a Slurm job
// array or with GNU parallel over ssh hosts, then merge them (emit.hpp).

#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <regex>
#include <thread>

#include "common/cli_checks.hpp"
#include "common/git_commit.hpp"
#include "common/input_error.hpp"
#include "common/map_io.hpp"
#include "common/scenario.hpp"
#include "tools/launch/child_process.hpp"
#include "tools/launch/episode.hpp"
#include "tools/pe_experiment/emit.hpp"
#include "tools/pe_experiment/episode_record.hpp"
#include "tools/pe_experiment/experiment_config.hpp"
#include "tools/pe_experiment/figures.hpp"
#include "tools/pe_experiment/journal.hpp"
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

// Plays one episode; nullopt when the run was stopped (SIGINT/SIGTERM) meanwhile: that episode is
// not recorded anywhere, so that --resume plays it again.
std::optional<EpisodeRecord> PlayEpisode(const pe::experiment::ExperimentConfig& config,
                                         const Job& job, const pe::Scenario& scenario,
                                         const Setup& setup) {
  const auto& entry = config.scenarios[job.scenario_index];
  pe::launch::EpisodeRequest request;
  request.scenario_path = entry.file;
  request.seed = job.seed;
  request.agent_overrides = config.AgentOverrides();
  request.work_dir = setup.work_root + "/" + entry.name + "_" + std::to_string(job.seed);
  request.sim_args = setup.sim_args;
  request.record = true;
  request.stop = &g_stop;
  pe::launch::EpisodeResult r;
  try {
    r = pe::launch::RunEpisode(request);
  } catch (const std::exception& e) {
    // Inside a worker thread an exception would end the whole run (std::terminate): it costs
    // this episode only, recorded as failed with the reason.
    r.failure = e.what();
  }
  if (g_stop) {
    std::error_code ec;
    fs::remove_all(request.work_dir, ec);
    return std::nullopt;
  }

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

// The flags that change results, as the journal header records them (effective values: the file's
// episodes and first seed when the flags were not given).
nlohmann::json ResultFlags(const pe::experiment::ExperimentConfig& config,
                           const std::vector<std::string>& sets, bool no_prediction,
                           bool no_smart_seeding, bool no_flee,
                           const std::vector<std::string>& sim_args) {
  return {{"episodes", config.episodes},
          {"first-seed", config.first_seed},
          {"set", sets},
          {"no-prediction", no_prediction},
          {"no-smart-seeding", no_smart_seeding},
          {"no-flee", no_flee},
          {"sim-arg", sim_args}};
}

// The experiment file with the result flags applied.
pe::experiment::ExperimentConfig BuildConfig(const std::string& experiment_path,
                                             const nlohmann::json& flags) {
  pe::experiment::ExperimentConfig config = pe::experiment::LoadExperimentConfig(experiment_path);
  config.episodes = flags.at("episodes").get<int>();
  config.first_seed = flags.at("first-seed").get<std::int64_t>();
  for (const std::string& kv : flags.at("set").get<std::vector<std::string>>()) {
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw pe::InputError("--set " + kv + ": expected section.key=value");
    }
    config.agent_settings[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  if (flags.at("no-prediction").get<bool>()) config.prediction = false;
  if (flags.at("no-smart-seeding").get<bool>()) config.smart_seeding = false;
  if (flags.at("no-flee").get<bool>()) config.flee = false;
  return config;
}

std::string Sha256OrMissing(const std::string& path) {
  try {
    return pe::Sha256OfFile(path);
  } catch (const std::exception&) {
    return "missing";
  }
}

// What produced a run: the journal's first line (docs/DESIGN.md section 7.1). The binaries are
// identified by SHA-256 (pe_experiment itself and the pe_sim and pe_agent it starts); the path is
// recorded for the reader and not compared.
nlohmann::json MakeHeader(const pe::experiment::ExperimentConfig& config,
                          const nlohmann::json& flags, int shard_index, int shard_count,
                          std::size_t jobs_total) {
  nlohmann::json scenarios = nlohmann::json::object();
  for (const auto& e : config.scenarios) scenarios[e.name] = pe::Sha256OfFile(e.file);
  std::error_code ec;
  const fs::path self = fs::canonical("/proc/self/exe", ec);
  const std::string bin = pe::launch::ExecutableDir();
  return {{"pe_experiment_journal", 1},
          {"experiment",
           {{"path", fs::absolute(config.path).lexically_normal().string()},
            {"sha256", pe::Sha256OfFile(config.path)},
            {"scenarios", scenarios}}},
          {"commit", pe::GitCommit()},
          {"binary",
           {{"path", self.string()},
            {"sha256", Sha256OrMissing(self.string())},
            {"pe_sim_sha256", Sha256OrMissing(bin + "/pe_sim")},
            {"pe_agent_sha256", Sha256OrMissing(bin + "/pe_agent")}}},
          {"flags", flags},
          {"shard", {{"index", shard_index}, {"count", shard_count}}},
          {"jobs_total", jobs_total}};
}

// The runner's fixed job order: scenario-major, then seed.
std::vector<Job> MakeQueue(const pe::experiment::ExperimentConfig& config) {
  std::vector<Job> queue;
  for (int s = 0; s < static_cast<int>(config.scenarios.size()); ++s) {
    for (int i = 0; i < config.episodes; ++i) queue.push_back({s, config.first_seed + i});
  }
  return queue;
}

// Checks that a journal's record belongs to job `index` of `queue`; throws InputError otherwise.
void CheckRecordJob(const std::string& journal, const std::vector<Job>& queue,
                    const pe::experiment::ExperimentConfig& config, std::size_t index,
                    const EpisodeRecord& r) {
  if (index >= queue.size() || config.scenarios[queue[index].scenario_index].name != r.scenario ||
      queue[index].seed != r.seed) {
    throw pe::InputError(journal + ": episode " + r.scenario + " seed " + std::to_string(r.seed) +
                         " (job " + std::to_string(index) + ") is not one of this experiment's");
  }
}

std::string Join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (const std::string& p : parts) out += (out.empty() ? "" : sep) + p;
  return out;
}

struct Inputs {
  pe::experiment::ExperimentConfig config;
  std::vector<pe::Scenario> scenarios;
  std::vector<pe::MapData> maps;
};

Inputs LoadInputs(pe::experiment::ExperimentConfig config) {
  Inputs in;
  for (const auto& e : config.scenarios) {
    in.scenarios.push_back(pe::LoadScenario(e.file));
    in.maps.push_back(pe::LoadMap(in.scenarios.back().map_path));
    pe::CheckScenarioOnMap(in.scenarios.back(), in.maps.back().grid);
  }
  in.config = std::move(config);
  return in;
}

// episodes.csv, Table I and the figures from `records` (job order); returns Table I's markdown.
std::string WriteOutputs(const Inputs& in, const std::vector<EpisodeRecord>& records,
                         const std::string& out_dir, double wall_s, const std::string& wall_note) {
  pe::experiment::WriteEpisodesCsv(records, out_dir + "/episodes.csv");
  const std::string md =
      pe::experiment::WriteTable1(in.config, records, out_dir, wall_s, wall_note);
  for (std::size_t s = 0; s < in.config.scenarios.size(); ++s) {
    pe::experiment::DrawPathsFigure(
        in.maps[s], in.scenarios[s], records, in.config.scenarios[s].name,
        out_dir + "/fig5_paths_" + in.config.scenarios[s].name + ".png");
  }
  pe::experiment::DrawBehaviourFigure(in.config, records, out_dir + "/fig6_behaviours.png");
  return md;
}

// A command's body: bad input ends it with its message and exit 2, any other failure with exit 1.
int Guarded(const std::function<int()>& body) {
  try {
    return body();
  } catch (const pe::InputError& e) {
    std::cerr << "pe_experiment: " << e.what() << "\n";
    return pe::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "pe_experiment: " << e.what() << "\n";
    return 1;
  }
}

int ReportFailed(const std::vector<EpisodeRecord>& records, const std::string& failed_root) {
  const auto failed = std::count_if(records.begin(), records.end(),
                                    [](const EpisodeRecord& r) { return r.outcome == "failed"; });
  if (failed == 0) return 0;
  std::cerr << "pe_experiment: " << failed << " of " << records.size()
            << " episodes failed (outcome 'failed' in episodes.csv, with the reason); their "
               "output is in "
            << failed_root << "/\n";
  return 1;
}

// --shard I/N: 1 <= I <= N.
std::pair<int, int> ParseShard(const std::string& text) {
  const std::regex re("([0-9]{1,6})/([0-9]{1,6})");
  std::smatch m;
  if (!std::regex_match(text, m, re)) {
    throw pe::InputError("--shard " + text + ": expected I/N, e.g. 1/4");
  }
  const int i = std::stoi(m[1]), n = std::stoi(m[2]);
  if (n < 1 || i < 1 || i > n) {
    throw pe::InputError("--shard " + text + ": expected I/N with 1 <= I <= N");
  }
  return {i, n};
}

int MergeMain(int argc, char** argv) {
  CLI::App app{"Merge shards' journals into one experiment's tables and figures",
               "pe_experiment merge"};
  std::vector<std::string> dirs;
  std::string out_dir;
  std::string experiment_override;
  app.add_option("dirs", dirs, "The shards' --out folders (each with a journal.jsonl)")->required();
  app.add_option("--out", out_dir, "Output folder of the merged run")->required();
  app.add_option("--experiment", experiment_override,
                 "The experiment file, when it is no longer where the shards recorded it (its "
                 "hash must still match)");
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;
  return Guarded([&] {
    std::vector<pe::experiment::JournalContents> journals;
    for (const std::string& d : dirs) {
      std::error_code ec;
      if (fs::equivalent(d, out_dir, ec)) {
        throw pe::InputError("merge: --out " + out_dir + " is one of the shards (" + d +
                             "); merge into a folder of its own");
      }
      const std::string path = d + "/" + pe::experiment::kJournalName;
      if (!fs::exists(path)) throw pe::InputError("merge: " + d + ": no journal (" + path + ")");
      journals.push_back(pe::experiment::ReadJournal(path));
      if (journals.back().header.is_null()) throw pe::InputError("merge: " + path + ": empty");
      if (journals.back().torn_tail) {
        std::cerr << "pe_experiment merge: " << path
                  << ": a torn last line (the shard was killed mid-write) is ignored\n";
      }
    }
    const nlohmann::json& header = journals.front().header;
    for (std::size_t i = 1; i < journals.size(); ++i) {
      const auto diffs = pe::experiment::HeaderDifferences(header, journals[i].header, false);
      if (!diffs.empty()) {
        throw pe::InputError("merge: " + dirs[i] + " was not run like " + dirs[0] + ": " +
                             Join(diffs, "; "));
      }
    }
    const std::string experiment_path = experiment_override.empty()
                                            ? header.at("experiment").at("path").get<std::string>()
                                            : experiment_override;
    if (!fs::exists(experiment_path)) {
      throw pe::InputError("merge: the experiment file " + experiment_path +
                           " is gone (--experiment FILE names where it is now)");
    }
    const std::string sha = pe::Sha256OfFile(experiment_path);
    if (sha != header.at("experiment").at("sha256").get<std::string>()) {
      throw pe::InputError("merge: " + experiment_path +
                           " is not the experiment file the shards ran (its hash differs)");
    }
    const Inputs in = LoadInputs(BuildConfig(experiment_path, header.at("flags")));
    const std::vector<Job> queue = MakeQueue(in.config);
    std::vector<std::optional<EpisodeRecord>> records(queue.size());
    std::vector<std::string> from(queue.size());
    for (std::size_t j = 0; j < journals.size(); ++j) {
      for (auto& [index, r] : journals[j].records) {
        CheckRecordJob(dirs[j] + "/" + pe::experiment::kJournalName, queue, in.config, index, r);
        if (records[index]) {
          throw pe::InputError("merge: episode " + r.scenario + " seed " + std::to_string(r.seed) +
                               " is in both " + from[index] + " and " + dirs[j]);
        }
        records[index] = std::move(r);
        from[index] = dirs[j];
      }
    }
    std::vector<std::string> missing;
    for (std::size_t k = 0; k < queue.size(); ++k) {
      if (!records[k]) {
        missing.push_back(in.config.scenarios[queue[k].scenario_index].name + " seed " +
                          std::to_string(queue[k].seed));
      }
    }
    if (!missing.empty()) {
      const std::size_t shown = std::min<std::size_t>(missing.size(), 5);
      throw pe::InputError(
          "merge: " + std::to_string(missing.size()) + " of " + std::to_string(queue.size()) +
          " episodes are in no shard (" +
          Join({missing.begin(), missing.begin() + static_cast<std::ptrdiff_t>(shown)}, ", ") +
          (shown < missing.size() ? ", ..." : "") + "); is a shard missing or unfinished?");
    }
    std::vector<EpisodeRecord> all;
    double wall_s = 0.0;
    for (auto& r : records) {
      wall_s += r->wall_time_s;
      all.push_back(std::move(*r));
    }
    fs::create_directories(out_dir);
    // The merged run has a journal of its own: all records, the shards' header as a 1/1 run.
    nlohmann::json merged_header = header;
    merged_header["shard"] = {{"index", 1}, {"count", 1}};
    merged_header["merged_from"] = dirs;
    {
      pe::experiment::JournalWriter journal(out_dir + "/" + pe::experiment::kJournalName,
                                            merged_header);
      for (std::size_t k = 0; k < all.size(); ++k) {
        journal.Append(pe::experiment::RecordToJson(all[k], k));
      }
    }
    const std::string md = WriteOutputs(in, all, out_dir, wall_s,
                                        "Summed wall time of the merged episodes (not the shards' "
                                        "elapsed time)");
    std::cout << md << "\nMerged " << dirs.size() << " shards (" << all.size() << " episodes) into "
              << out_dir << "/.\n";
    return ReportFailed(all, "the shards' failed");
  });
}

// --emit: writes the engine's scripts (emit.hpp) and says what it wrote and how to start them.
int Emit(const std::string& engine, int shards, std::size_t jobs_total, const std::string& sshlogin,
         int jobs, const std::string& experiment_path, const std::string& out_dir,
         const std::string& name, std::vector<std::string> run_args) {
  if (static_cast<std::size_t>(shards) > jobs_total) {
    throw pe::InputError("--shards " + std::to_string(shards) + ": the run has only " +
                         std::to_string(jobs_total) +
                         " episodes (scenarios x episodes); a shard would play none");
  }
  if (engine == "slurm" && !sshlogin.empty()) {
    throw pe::InputError("--sshlogin is for --emit parallel (Slurm picks the nodes)");
  }
  pe::experiment::EmitRequest r;
  r.engine = engine;
  r.shards = shards;
  // Absolute paths: the scripts run from anywhere (a Slurm node, an ssh host's home).
  fs::path out = fs::absolute(out_dir).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();
  r.out_dir = out.string();
  r.binary = fs::canonical("/proc/self/exe").string();
  r.experiment = fs::absolute(experiment_path).lexically_normal().string();
  r.job_name = "pe_" + std::regex_replace(name, std::regex("[^A-Za-z0-9_-]"), "_");
  r.run_args = std::move(run_args);
  r.jobs = jobs;
  r.sshlogin = sshlogin.empty() ? ":" : sshlogin;
  const std::vector<std::string> files = pe::experiment::EmitScripts(r);
  std::cout << "Wrote " << Join(files, ", ") << " (" << shards << " shards into " << r.out_dir
            << "/shard_I/, merged into " << r.out_dir << "/).\nStart: bash " << files.front()
            << (engine == "slurm" ? " [sbatch options, e.g. --partition=P]"
                                  : " [GNU parallel options]")
            << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "merge") return MergeMain(argc - 1, argv + 1);
  CLI::App app{"Reproduce the paper's experiments: Table I, Fig. 5, Fig. 6"};
  app.footer("pe_experiment merge DIR... --out DIR: one run's tables and figures from its shards");
  std::string experiment_path = DefaultExperiment();
  std::string out_dir = "out/experiment";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int episodes = 0;
  std::int64_t first_seed = -1;
  bool no_prediction = false, no_smart_seeding = false, no_flee = false, resume = false;
  std::string shard = "1/1";
  std::vector<std::string> sets;
  app.add_option("experiment", experiment_path, "Experiment YAML file")->capture_default_str();
  CLI::Option* jobs_option = app.add_option("-j,--jobs", jobs, "Episodes in parallel")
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
  CLI::Option* resume_option =
      app.add_flag("--resume", resume,
                   "Go on from --out's journal: play only the episodes not in it (refused when the "
                   "experiment file, the commit, the binaries or the result flags differ)");
  CLI::Option* shard_option =
      app.add_option("--shard", shard,
                     "Play only the episodes whose index in the job order (scenario-major) mod N "
                     "is I-1; merge the shards with pe_experiment merge")
          ->capture_default_str();
  std::string emit;
  int emit_shards = 0;
  std::vector<std::string> sshlogins;
  CLI::Option* emit_option =
      app.add_option("--emit", emit,
                     "Play nothing; write scripts that run --shards N shards of this command on "
                     "a Slurm job array (slurm) or with GNU parallel (parallel), then merge them "
                     "into --out")
          ->check(CLI::IsMember({"slurm", "parallel"}));
  CLI::Option* shards_option =
      app.add_option("--shards", emit_shards, "Number of shards for --emit")
          ->check(CLI::Range(1, 100000));
  CLI::Option* sshlogin_option = app.add_option(
      "--sshlogin", sshlogins,
      "--emit parallel: GNU parallel's hosts, e.g. :,node1,alice@node2 (repeatable; default : "
      "is this machine)");
  emit_option->needs(shards_option)->excludes(resume_option)->excludes(shard_option);
  shards_option->needs(emit_option);
  sshlogin_option->needs(emit_option);
  if (const std::optional<int> code = pe::ParseCommandLine(app, argc, argv)) return *code;

  return Guarded([&] {
    const auto [shard_index, shard_count] = ParseShard(shard);
    pe::experiment::ExperimentConfig file_config =
        pe::experiment::LoadExperimentConfig(experiment_path);
    if (episodes > 0) file_config.episodes = episodes;
    if (first_seed >= 0) file_config.first_seed = first_seed;
    const nlohmann::json flags =
        ResultFlags(file_config, sets, no_prediction, no_smart_seeding, no_flee, sim_args);
    const Inputs in = LoadInputs(BuildConfig(experiment_path, flags));
    const pe::experiment::ExperimentConfig& config = in.config;
    const std::vector<Job> queue = MakeQueue(config);
    if (!emit.empty()) {
      // The inputs are loaded above, so that bad ones stop here rather than in every shard.
      std::vector<std::string> run_args;
      if (jobs_option->count() > 0) run_args.push_back("--jobs=" + std::to_string(jobs));
      if (episodes > 0) run_args.push_back("--episodes=" + std::to_string(episodes));
      if (first_seed >= 0) run_args.push_back("--first-seed=" + std::to_string(first_seed));
      for (const std::string& kv : sets) run_args.push_back("--set=" + kv);
      if (no_prediction) run_args.push_back("--no-prediction");
      if (no_smart_seeding) run_args.push_back("--no-smart-seeding");
      if (no_flee) run_args.push_back("--no-flee");
      for (const std::string& a : sim_args) run_args.push_back("--sim-arg=" + a);
      return Emit(emit, emit_shards, queue.size(), Join(sshlogins, ","),
                  jobs_option->count() > 0 ? jobs : 0, experiment_path, out_dir, config.name,
                  run_args);
    }
    // The commands every episode starts, before any episode: a missing one is bad input (exit 2,
    // naming it), not one failed episode after another.
    for (const char* command : {"pe_sim", "pe_agent"}) pe::launch::RequireCommand(command);
    const nlohmann::json header = MakeHeader(config, flags, shard_index, shard_count, queue.size());
    const auto in_this_shard = [si = shard_index, sc = shard_count](std::size_t k) {
      return static_cast<int>(k % sc) == si - 1;
    };

    fs::create_directories(out_dir);
    const Setup setup{out_dir + "/episodes_work", out_dir + "/failed", sim_args};
    const std::string& work_root = setup.work_root;
    const std::string& failed_root = setup.failed_root;
    const std::string journal_path = out_dir + "/" + pe::experiment::kJournalName;

    std::vector<std::optional<EpisodeRecord>> records(queue.size());
    std::unique_ptr<pe::experiment::JournalWriter> journal;
    if (resume) {
      if (!fs::exists(journal_path)) {
        throw pe::InputError("--resume: no journal in " + out_dir + " (" + journal_path + ")");
      }
      pe::experiment::JournalContents old = pe::experiment::ReadJournal(journal_path);
      if (old.header.is_null()) throw pe::InputError("--resume: " + journal_path + " is empty");
      const auto diffs = pe::experiment::HeaderDifferences(old.header, header, true);
      if (!diffs.empty()) {
        throw pe::InputError(
            "--resume: " + journal_path +
            " was written by a different run (journal vs now): " + Join(diffs, "; "));
      }
      for (auto& [index, r] : old.records) {
        CheckRecordJob(journal_path, queue, config, index, r);
        if (!in_this_shard(index) || records[index]) {
          throw pe::InputError(journal_path + ": episode " + r.scenario + " seed " +
                               std::to_string(r.seed) + " is twice in it or not in this shard");
        }
        records[index] = std::move(r);
      }
      if (old.torn_tail) {
        std::cerr << "pe_experiment: " << journal_path
                  << ": its torn last line (a crash mid-write) is dropped; that episode is "
                     "played again\n";
      }
      journal =
          std::make_unique<pe::experiment::JournalWriter>(journal_path, nullptr, old.good_bytes);
    } else {
      if (fs::exists(journal_path)) {
        // A fresh run never destroys the last run's journal: it is kept beside the new one.
        fs::rename(journal_path, out_dir + "/journal.prev.jsonl");
        std::cerr << "pe_experiment: the previous journal is kept as " << out_dir
                  << "/journal.prev.jsonl (--resume goes on from a journal instead)\n";
      }
      fs::remove_all(failed_root);  // a previous run's
      journal = std::make_unique<pe::experiment::JournalWriter>(journal_path, header);
    }
    fs::create_directories(work_root);

    std::vector<std::size_t> todo;
    std::size_t in_shard = 0;
    for (std::size_t k = 0; k < queue.size(); ++k) {
      if (!in_this_shard(k)) continue;
      ++in_shard;
      if (!records[k]) todo.push_back(k);
    }
    if (resume) {
      std::cerr << "pe_experiment: resuming: " << in_shard - todo.size() << " of " << in_shard
                << " episodes are in the journal, " << todo.size() << " to play\n";
    }
    std::mutex progress_mutex;
    std::string journal_error;
    int done = 0, evader_wins = 0, pursuer_wins = 0, other = 0;
    signal(SIGINT, OnSignal);
    signal(SIGTERM, OnSignal);
    const auto t0 = std::chrono::steady_clock::now();
    pe::experiment::ParallelFor(
        todo.size(), jobs,
        [&](std::size_t t) {
          const std::size_t k = todo[t];
          std::optional<EpisodeRecord> rec =
              PlayEpisode(config, queue[k], in.scenarios[queue[k].scenario_index], setup);
          if (!rec) return;  // stopped: not recorded, --resume plays it again
          try {
            journal->Append(pe::experiment::RecordToJson(*rec, k));
          } catch (const std::exception& e) {
            // A record that cannot be kept (disk full, ...) ends the run: going on would play
            // episodes that are lost.
            std::lock_guard<std::mutex> lock(progress_mutex);
            if (journal_error.empty()) journal_error = e.what();
            g_stop = true;
            return;
          }
          std::lock_guard<std::mutex> lock(progress_mutex);
          records[k] = std::move(rec);
          ++done;
          evader_wins += records[k]->outcome == "evader_won";
          pursuer_wins += records[k]->outcome == "pursuer_won";
          other += records[k]->outcome != "evader_won" && records[k]->outcome != "pursuer_won";
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          const double left = elapsed / done * (todo.size() - done);
          std::cerr << "\r[" << done << "/" << todo.size() << "] evader " << evader_wins
                    << ", pursuer " << pursuer_wins << ", other " << other << "; "
                    << static_cast<int>(elapsed) << " s elapsed, about " << static_cast<int>(left)
                    << " s left   " << std::flush;
        },
        &g_stop);
    std::cerr << "\n";
    journal.reset();
    const double wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::error_code ec;
    fs::remove_all(work_root, ec);  // failed episodes' folders were moved to failed_root
    if (!journal_error.empty()) {
      std::cerr << "pe_experiment: " << journal_error << "; stopped after " << done
                << " episodes of this run, which are in " << journal_path << "\n";
      return 1;
    }
    if (g_stop) {
      std::cerr << "pe_experiment: interrupted after " << done
                << " episodes of this run; every finished episode is in " << journal_path
                << "; the same command with --resume goes on\n";
      return 130;
    }
    std::vector<EpisodeRecord> played;
    for (auto& r : records) {
      if (r) played.push_back(std::move(*r));
    }
    const std::string md = WriteOutputs(
        in, played, out_dir, wall_s,
        resume ? "Wall time of this resumed run (the journal's earlier episodes not counted)"
               : "Wall time of the whole run");
    std::cout << md << "\nWrote " << out_dir
              << "/ (journal.jsonl, table1.md/.csv/.json, episodes.csv, fig5_paths_*"
              << ".png, fig6_behaviours.png) in " << wall_s << " s of wall time with -j " << jobs
              << ".\n";
    return ReportFailed(played, failed_root);
  });
}
