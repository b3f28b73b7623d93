#include "agent/tasks/telemetry_task.hpp"

#include <cassert>

namespace pe::agent {

TelemetryTask::TelemetryTask(const AgentConfig& config, TelemetrySources sources)
    : robot_id_(config.robot_id), role_(RoleName(config.role)), src_(sources) {
  assert(src_.modes && src_.counters && src_.scheduler && src_.out);
}

void TelemetryTask::Run(AgentState& state) {
  TelemetryData& t = *src_.out;
  t.nonce = state.frame.nonce;
  t.utime_us = state.frame.utime_us;
  t.tick = state.frame.tick;
  t.robot_id = robot_id_;
  t.role = role_;
  t.mode = state.behaviour.mode;
  t.mode_time_s = src_.modes->times();
  t.goal = state.behaviour.goal;
  t.path.clear();
  t.path_feasible = false;
  t.path_cost = 0.0;
  t.planner_cycles = state.planner_cycles;
  if (state.path) {
    t.path = state.path->knots;
    t.path_feasible = state.path->feasible;
    t.path_cost = state.path->cost;
  }
  t.prediction = state.behaviour.prediction;
  t.prediction_pattern = state.behaviour.prediction_pattern;
  t.sees_other = state.sees_other;
  t.first_sighting_s = state.first_sighting_s;
  t.turn_rate_cmd_rps = state.turn_rate_cmd_rps;
  t.max_turn_rate_jump_rps = state.max_turn_rate_jump_rps;
  t.counters = *src_.counters;
  t.tasks = src_.scheduler->status();
  state.telemetry_due = true;
}

}  // namespace pe::agent
