#pragma once
// The agent's end-of-run summary (pe_agent --summary-out FILE), read by pe_experiment
// (tools/pe_experiment/episode_record.cpp, ReadAgentSummary):
//   {"robot_id", "role", "mode_time_s": {mode: s}, "first_sighting_s" (-1 if never),
//    "predictions": [{"t_s", "target_t_s", "x_m", "y_m"}], "max_turn_rate_jump_rps",
//    "max_path_turn_rate_jump_rps", "planner_cycles", "stuck_firings", "stalled_s" (odometry),
//    "stall_causes_s": {cause: s} (what it was doing at the end of each stalled window),
//    "holds_s": [[from, to]] (declared holds, sensor time), "stuck_events": [{"t_s", "x_m", "y_m",
//    "mode", "avoidance_share", "guard_share", "spin_share", "infeasible_share",
//    "goal_distance_m"}] (the first 1000 firings, shares of the detector's window),
//    "frames": {"accepted", "rejected", "foreign", "repeated", "stale", "superseded"},
//    "tasks": [{"name", "period_s", "runs", "mean_run_us", "max_run_us", "overruns", "skipped",
//    "max_gap_s"}] (skipped: due runs passed over for frames not handled; max_gap_s: the longest
//    sensor time between two runs)}

#include <string>

#include "agent/firmware.hpp"

namespace pe::agent {

std::string SummaryJson(const Firmware& firmware);

// Writes SummaryJson to `file` through a temporary file and a rename, so that a reader never sees
// half a file. Throws InputError when it cannot be written.
void WriteSummary(const Firmware& firmware, const std::string& file);

}  // namespace pe::agent
