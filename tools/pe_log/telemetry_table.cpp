#include "tools/pe_log/telemetry_table.hpp"

#include <cmath>

#include "common/input_error.hpp"

namespace pe::logs {

void WriteTelemetryTable(const EpisodeLog& log, const std::string& robot_id, std::ostream& out) {
  const auto it = log.telemetry().find(robot_id);
  if (it == log.telemetry().end() || it->second.empty()) {
    throw InputError("the log has no telemetry of robot " + robot_id);
  }
  out << "t_s,x_m,y_m,theta_rad,mode,goal_x_m,goal_y_m,path_feasible,path_knots,next_knot_x_m,"
         "next_knot_y_m,path_cost,path_length_m,sees_other,turn_rate_cmd_rps\n";
  for (const pe::agent_telemetry_t& t : it->second) {
    out << t.utime * 1e-6 << ",";
    const pe::robot_state_t* pose = nullptr;
    if (const pe::world_state_t* w = LastAtOrBefore(log.truth(), t.utime)) {
      for (const pe::robot_state_t& r : w->robots) {
        if (r.robot_id == robot_id) pose = &r;
      }
    }
    if (pose) {
      out << pose->x << "," << pose->y << "," << pose->theta << ",";
    } else {
      out << ",,,";
    }
    out << t.mode << ",";
    if (t.has_goal) {
      out << t.goal_x << "," << t.goal_y << ",";
    } else {
      out << ",,";
    }
    out << (t.path_feasible ? 1 : 0) << "," << t.path_len << ",";
    if (t.path_len >= 2) {
      out << t.path_x[1] << "," << t.path_y[1] << ",";
    } else {
      out << ",,";
    }
    double length_m = 0.0;
    for (int i = 1; i < t.path_len; ++i) {
      length_m += std::hypot(t.path_x[i] - t.path_x[i - 1], t.path_y[i] - t.path_y[i - 1]);
    }
    out << t.path_cost << "," << length_m << ",";
    out << (t.sees_other ? 1 : 0) << "," << t.turn_rate_cmd << "\n";
  }
}

}  // namespace pe::logs
