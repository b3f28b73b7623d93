#pragma once
// The numbers of a logged episode, as the live run printed them: outcome and Table I figures from
// the final EPISODE, time per behaviour from each agent's last TELEMETRY.

#include <nlohmann/json.hpp>

#include "tools/pe_log/episode_log.hpp"

namespace pe::logs {

// Keys as pe_run's line (outcome, reason, sim_time_s, ticks, evader_goal_distance_in,
// pursuer_evader_distance_in, seed) plus nonce, clock_mode, scenario, git_commit, complete
// (false when the log has no final EPISODE: then the last one is used), mode_time_s
// {robot id: {mode: s}}, last_mode {robot id: mode}, and the log's counts. Numbers are rounded
// to the 10 significant digits that pe_sim prints, so that they compare equal.
nlohmann::json Summarize(const EpisodeLog& log);

}  // namespace pe::logs
