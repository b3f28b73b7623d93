#include "agent/summary.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/input_error.hpp"

namespace pe::agent {

std::string SummaryJson(const Firmware& fw) {
  const AgentState& s = fw.state();
  nlohmann::ordered_json j;
  j["robot_id"] = fw.config().robot_id;
  j["role"] = RoleName(fw.config().role);
  nlohmann::ordered_json modes = nlohmann::ordered_json::object();
  for (const auto& [mode, seconds] : fw.mode_times()) modes[mode] = seconds;
  j["mode_time_s"] = modes;
  j["first_sighting_s"] = s.first_sighting_s;
  nlohmann::ordered_json predictions = nlohmann::ordered_json::array();
  for (const PredictionRecord& p : s.predictions) {
    predictions.push_back(
        {{"t_s", p.t_s}, {"target_t_s", p.target_t_s}, {"x_m", p.point.x()}, {"y_m", p.point.y()}});
  }
  j["predictions"] = predictions;
  j["max_turn_rate_jump_rps"] = s.max_turn_rate_jump_rps;
  j["max_path_turn_rate_jump_rps"] = s.max_path_turn_rate_jump_rps;
  j["planner_cycles"] = s.planner_cycles;
  const MotionAccount& motion = fw.motion();
  j["stuck_firings"] = motion.stuck_firings();
  nlohmann::ordered_json firings = nlohmann::ordered_json::array();
  for (const StuckFiring& f : motion.firings()) {
    firings.push_back({{"t_s", f.t_s},
                       {"x_m", f.position.x()},
                       {"y_m", f.position.y()},
                       {"mode", f.mode},
                       {"avoidance_share", f.avoidance_share},
                       {"guard_share", f.guard_share},
                       {"spin_share", f.spin_share},
                       {"infeasible_share", f.infeasible_share},
                       {"goal_distance_m", f.has_goal ? f.goal_distance_m : -1.0}});
  }
  j["stuck_events"] = firings;
  j["stalled_s"] = motion.stalled_s();
  const StallCauses& sc = motion.stall_causes();
  j["stall_causes_s"] = {{"random_walk", sc.random_walk_s},
                         {"turning_in_place", sc.turning_in_place_s},
                         {"body_guard", sc.body_guard_s},
                         {"blocked_reflex", sc.blocked_reflex_s},
                         {"avoidance", sc.avoidance_s},
                         {"infeasible_at_robot", sc.infeasible_at_robot_s},
                         {"infeasible_path", sc.infeasible_path_s},
                         {"no_goal", sc.no_goal_s},
                         {"other", sc.other_s}};
  nlohmann::ordered_json holds = nlohmann::ordered_json::array();
  for (const auto& [from_s, to_s] : motion.holds()) holds.push_back({from_s, to_s});
  j["holds_s"] = holds;
  const FrameCounters& c = fw.counters();
  j["frames"] = {{"accepted", c.accepted}, {"rejected", c.rejected}, {"foreign", c.foreign},
                 {"repeated", c.repeated}, {"stale", c.stale},       {"superseded", c.superseded}};
  // Wall-clock figures of each task (status only: they vary from run to run).
  nlohmann::ordered_json tasks = nlohmann::ordered_json::array();
  for (const TaskStatus& t : fw.task_status()) {
    tasks.push_back(
        {{"name", t.name},
         {"period_s", t.period_s},
         {"runs", t.runs},
         {"mean_run_us", t.runs > 0 ? t.total_run_us / static_cast<double>(t.runs) : 0.0},
         {"max_run_us", t.max_run_us},
         {"overruns", t.overruns},
         {"skipped", t.skipped},
         {"max_gap_s", t.max_gap_s}});
  }
  j["tasks"] = tasks;
  return j.dump() + "\n";
}

void WriteSummary(const Firmware& fw, const std::string& file) {
  const std::string tmp = file + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp);
    if (!out) throw InputError("--summary-out " + file + ": cannot open " + tmp + " for writing");
    out << SummaryJson(fw);
    out.flush();
    if (!out) throw InputError("--summary-out " + file + ": write failed");
  }
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError("--summary-out " + file + ": cannot rename " + tmp + " into place");
  }
}

}  // namespace pe::agent
