#include "tools/launch/episode.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "common/input_error.hpp"
#include "tools/launch/agent_configs.hpp"
#include "tools/launch/child_process.hpp"
#include "tools/launch/lcm_port.hpp"

namespace pe::launch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool IsExecutableFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && access(p.c_str(), X_OK) == 0;
}

std::optional<std::string> FindCommand(const std::string& name) {
  const fs::path beside = fs::path(ExecutableDir()) / name;
  if (IsExecutableFile(beside)) return beside.string();
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    if (!dir.empty() && IsExecutableFile(fs::path(dir) / name)) return name;  // execvp finds it
    start = end + 1;
  }
  return std::nullopt;
}

std::string Sibling(const std::string& name) {
  // A command found nowhere is started by name anyway: ChildProcess then fails with the reason.
  return FindCommand(name).value_or(name);
}

// An agent's own failure, as opposed to being ended from outside or by its watchdog (exit 0).
bool FailedOnItsOwn(int code) {
  if (code >= 1 && code <= 127) return true;
  for (const int sig : {SIGSEGV, SIGABRT, SIGBUS, SIGFPE, SIGILL}) {
    if (code == 128 + sig) return true;
  }
  return false;
}

std::string MakeTempDir() {
  std::string tmpl = (fs::temp_directory_path() / "pe_run_XXXXXX").string();
  if (mkdtemp(tmpl.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder");
  return tmpl;
}

std::string Tail(const std::string& text, std::size_t max_chars = 600) {
  return text.size() <= max_chars ? text : "..." + text.substr(text.size() - max_chars);
}

// Why the episode cannot go on: the first agent that failed on its own, with its exit code and
// the last line of its stderr; nullopt while every agent runs (or ended in a way pe_sim handles).
std::optional<std::string> AgentFailure(const WrittenConfigs& configs,
                                        std::vector<std::unique_ptr<ChildProcess>>& agents,
                                        const std::string& dir) {
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const std::optional<int> code = agents[i]->Wait(std::chrono::milliseconds(0));
    if (!code || !FailedOnItsOwn(*code)) continue;
    const std::string& id = configs.agents[i].id;
    const std::string err = LastLine(ReadTextFile(dir + "/agent_" + id + ".err"));
    return "the agent of robot " + id + " (pe_agent) exited with code " + std::to_string(*code) +
           " before the episode ended" + (err.empty() ? std::string() : ": " + err);
  }
  return std::nullopt;
}

}  // namespace

std::string RequireCommand(const std::string& name) {
  if (std::optional<std::string> found = FindCommand(name)) return *found;
  throw InputError(name + ": no such command beside " + ExecutableDir() +
                   "/ nor on PATH (it is built into the same bin/ folder: build the project, or "
                   "put the folder on PATH)");
}

nlohmann::json EpisodeResult::Summary() const {
  nlohmann::json j;
  j["outcome"] = finished ? outcome : "failed";
  if (!finished) j["failure"] = failure;
  const auto get = [&](const char* key) { return sim.contains(key) ? sim[key] : nlohmann::json(); };
  j["sim_time_s"] = get("sim_time_s");
  j["wall_time_s"] = wall_time_s;
  j["evader_goal_distance_in"] = get("evader_goal_distance_in");
  j["pursuer_evader_distance_in"] = get("pursuer_evader_distance_in");
  j["seed"] = seed;
  if (sim.contains("reason")) j["reason"] = sim["reason"];
  if (sim.contains("ticks")) j["ticks"] = sim["ticks"];
  if (sim.contains("frames_resent")) j["frames_resent"] = sim["frames_resent"];
  if (sim.contains("digest")) j["digest"] = sim["digest"];
  return j;
}

std::map<std::string, std::string> OverridesForMode(std::map<std::string, std::string> overrides,
                                                    const std::string& mode) {
  if (mode == "lockstep") overrides.emplace("watchdog.stop_on_silence", "false");
  // Real time: the planner plans for its wall-time budget (planner.time_budget_ms) each tick, so
  // that a slow machine still answers in time; a cycle count is for reproducible lockstep.
  if (mode == "realtime") overrides.emplace("planner.budget", "time");
  return overrides;
}

EpisodeResult RunEpisode(const EpisodeRequest& request) {
  EpisodeResult result;
  const auto t0 = Clock::now();
  result.work_dir = request.work_dir.empty() ? MakeTempDir() : request.work_dir;
  fs::create_directories(result.work_dir);
  result.lcm_url = request.lcm_url.empty() ? FreshLcmUrl() : request.lcm_url;
  // The URL's port claim (FreshLcmUrl) is given up when the episode is over, however it ends.
  struct ReleaseAtEnd {
    std::string url;
    ~ReleaseAtEnd() { ReleaseLcmUrl(url); }
  } const release{result.lcm_url};

  const std::map<std::string, std::string> overrides =
      OverridesForMode(request.agent_overrides, request.mode);
  const WrittenConfigs configs = [&] {
    try {
      return WriteAgentConfigs(request.scenario_path, request.seed, overrides, result.work_dir);
    } catch (...) {
      // Bad input (exit 2) leaves no temporary folder behind.
      if (request.work_dir.empty()) {
        std::error_code ec;
        fs::remove_all(result.work_dir, ec);
      }
      throw;
    }
  }();
  result.seed = configs.seed;
  const std::string& dir = result.work_dir;
  const bool monitor = request.monitor || !request.log_path.empty();

  std::unique_ptr<ChildProcess> logger;
  std::unique_ptr<ChildProcess> sim;
  std::vector<std::unique_ptr<ChildProcess>> agents;
  try {
    if (!request.log_path.empty()) {
      const std::vector<std::string> argv =
          request.logger == "lcm-logger"
              ? std::vector<std::string>{"lcm-logger", "--quiet", "--force",
                                         "--lcm-url=" + result.lcm_url, request.log_path}
              : std::vector<std::string>{Sibling("pe_log"), "record", request.log_path, "--lcm-url",
                                         result.lcm_url};
      logger = std::make_unique<ChildProcess>(argv, dir + "/logger.out", dir + "/logger.err");
      // Neither logger gives a ready signal; the simulator's start-up handshake repeats tick 0, and
      // PROVENANCE is sent again at the end, so a short head start is enough.
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }

    std::vector<std::string> sim_argv = {
        Sibling("pe_sim"), request.scenario_path,        "--mode",    request.mode,
        "--seed",          std::to_string(configs.seed), "--lcm-url", result.lcm_url,
        "--quiet"};
    if (request.mode == "realtime") {
      sim_argv.insert(sim_argv.end(), {"--speed", std::to_string(request.speed)});
    }
    if (monitor) sim_argv.push_back("--monitor");
    if (request.record) sim_argv.insert(sim_argv.end(), {"--truth-out", dir + "/truth.csv"});
    sim_argv.insert(sim_argv.end(), request.sim_args.begin(), request.sim_args.end());
    sim = std::make_unique<ChildProcess>(sim_argv, dir + "/sim.out", dir + "/sim.err");

    for (const AgentConfigFile& agent : configs.agents) {
      std::vector<std::string> argv = {
          Sibling("pe_agent"), "--role",   agent.role,  "--id",         agent.id,
          "--config",          agent.path, "--lcm-url", result.lcm_url, "--quiet"};
      if (const auto it = request.policy_by_role.find(agent.role);
          it != request.policy_by_role.end()) {
        argv.insert(argv.end(), {"--policy", it->second});
      }
      if (monitor) argv.push_back("--monitor");
      if (request.record) {
        argv.insert(argv.end(), {"--summary-out", dir + "/summary_" + agent.id + ".json"});
      }
      agents.push_back(std::make_unique<ChildProcess>(argv, dir + "/agent_" + agent.id + ".out",
                                                      dir + "/agent_" + agent.id + ".err"));
    }
  } catch (const std::runtime_error& e) {
    // A command that cannot be started (missing, not executable) costs this episode, not the run
    // of whoever called us (pe_experiment's worker threads): the processes started so far end
    // with their ChildProcess, and the folder is kept.
    result.failure = e.what();
    result.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  }

  std::optional<int> sim_code;
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(request.wall_timeout_s));
  while (!sim_code) {
    sim_code = sim->Wait(std::chrono::milliseconds(20));
    if (sim_code) break;
    if (request.stop && request.stop->load()) {
      sim->Signal(SIGTERM);  // the simulator ends the episode as aborted and says so
      sim_code = sim->Wait(std::chrono::seconds(3));
      if (!sim_code) sim_code = sim->Stop(std::chrono::milliseconds(500));
      break;
    }
    if (const std::optional<std::string> why = AgentFailure(configs, agents, dir)) {
      result.failure = *why;
      sim->Signal(SIGTERM);  // the simulator ends the episode (aborted, interrupted)
      if (!sim->Wait(std::chrono::seconds(3))) sim->Stop(std::chrono::milliseconds(500));
      break;
    }
    if (Clock::now() > deadline) {
      result.failure = "the episode did not end within the wall-time limit of " +
                       std::to_string(request.wall_timeout_s) + " s";
      sim_code = sim->Stop(std::chrono::milliseconds(2000));
      break;
    }
  }

  for (auto& a : agents) a->Stop(std::chrono::milliseconds(2000));
  if (logger) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the last EPISODE messages
    logger->Stop(std::chrono::milliseconds(3000), SIGINT);
  }

  result.wall_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string line = LastLine(ReadTextFile(dir + "/sim.out"));
  try {
    if (!line.empty()) result.sim = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    result.sim = nlohmann::json();
  }
  if (result.sim.is_object() && result.sim.contains("outcome")) {
    result.finished = result.failure.empty();
    result.outcome = result.sim["outcome"].get<std::string>();
  } else if (result.failure.empty()) {
    const std::string err = Tail(ReadTextFile(dir + "/sim.err"));
    result.failure = "pe_sim exited with code " + std::to_string(sim_code.value_or(-1)) +
                     " without a result" + (err.empty() ? "" : ": " + err);
  }
  // A failed episode keeps its folder (process output) for the user to read.
  if (result.finished && !request.keep_work_dir && request.work_dir.empty()) {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  return result;
}

}  // namespace pe::launch
