#pragma once
// Runs one episode as real processes: pe_sim and one pe_agent per robot (and a logger with a
// log file), all on an LCM URL of their own, and returns the simulator's result line.

#include <atomic>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pe::launch {

struct EpisodeRequest {
  std::string scenario_path;
  std::optional<std::int64_t> seed;  // the scenario's seed when absent
  std::string mode = "lockstep";     // lockstep | realtime
  double speed = 1.0;                // real-time speed factor
  std::string lcm_url;               // "" = a fresh URL (own port, ttl=0)
  std::string log_path;              // "" = no log
  // Who records the log: "pe_log" (`pe_log record`, lossless: a deep subscription queue) or
  // "lcm-logger" (Debian's, whose 30-message queue drops messages of a fast lockstep episode).
  // Both write LCM's log-file format, so lcm-logplayer and pe_log read either.
  std::string logger = "pe_log";
  // pe_sim and the agents publish the monitor channels (TRUTH, TELEMETRY_<ID>, BELIEF_<ID>) for
  // a viewer or test listening on lcm_url. A log (log_path) turns it on; --record does not need it
  // (its records are files).
  bool monitor = false;
  std::string work_dir;  // configs and process output; "" = a temporary folder
  bool keep_work_dir = false;
  // Record the episode into work_dir: pe_sim's ground truth (truth.csv) and each agent's own
  // account (summary_<id>.json: time per behaviour, first sighting, predictions).
  bool record = false;
  std::map<std::string, std::string> policy_by_role;  // role -> scripted policy (tests, baselines)
  std::map<std::string, std::string>
      agent_overrides;                      // "section.key" -> YAML value for agent configs
  std::vector<std::string> sim_args;        // extra pe_sim flags
  double wall_timeout_s = 900.0;            // the whole episode, including start-up
  const std::atomic<bool>* stop = nullptr;  // set from a signal handler: end everything now
};

struct EpisodeResult {
  bool finished = false;  // the simulator reported an outcome (aborted included)
  std::string failure;    // why there is no outcome (when !finished)
  nlohmann::json sim;     // the simulator's JSON result line
  std::string outcome;    // pursuer_won | evader_won | timeout | aborted
  std::int64_t seed = 0;
  double wall_time_s = 0.0;
  std::string lcm_url;
  std::string work_dir;

  // The launcher's one-line JSON summary (pe_run prints it).
  nlohmann::json Summary() const;
};

// The agents' setting overrides for a clock mode: in lockstep the watchdog's stop on silence is
// off (watchdog.stop_on_silence: a stop answers the last tick, and a simulator still waiting for
// that tick's lost answer would take it for the answer); in real time the planner runs on its
// wall-time budget (planner.budget: time). Overrides already set win.
std::map<std::string, std::string> OverridesForMode(std::map<std::string, std::string> overrides,
                                                    const std::string& mode);

// The command `name` (pe_sim, pe_agent, pe_log) as the launcher starts it: the executable file
// beside the running program, else the first on PATH. Throws InputError naming the command and
// where it was looked for when there is none, so that a runner stops before any episode.
std::string RequireCommand(const std::string& name);

// An agent that exits on its own with an error (exit code 1-127, or a crash: SIGSEGV, SIGABRT,
// SIGBUS, SIGFPE, SIGILL) before pe_sim has ended the episode ends it at once: pe_sim is stopped
// and the episode is not finished, its failure naming the robot, the exit code and the last line
// of the agent's stderr. An agent killed from outside (SIGKILL, SIGTERM) or one that exits 0 (its
// watchdog) is left to pe_sim, whose silence timeout ends the episode `aborted`, naming the robot.
EpisodeResult RunEpisode(const EpisodeRequest& request);

}  // namespace pe::launch
