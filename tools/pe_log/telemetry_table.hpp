#pragma once
// `pe_log telemetry`: one robot's telemetry as a CSV table, each row beside the robot's ground
// truth at that time, for reading what an agent was doing (mode, goal, best path) when it stalled.

#include <ostream>
#include <string>

#include "tools/pe_log/episode_log.hpp"

namespace pe::logs {

// Columns: t_s, x_m, y_m, theta_rad (truth), mode, goal_x_m, goal_y_m (empty without a goal),
// path_feasible, path_knots, next_knot_x_m, next_knot_y_m, sees_other, turn_rate_cmd_rps.
// Throws InputError when the log has no telemetry of robot_id.
void WriteTelemetryTable(const EpisodeLog& log, const std::string& robot_id, std::ostream& out);

}  // namespace pe::logs
