#pragma once
// The agent's telemetry as plain data (mirrors pe::agent_telemetry_t; the LCM driver converts).

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "agent/scheduler.hpp"
#include "agent/state.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

struct TelemetryData {
  std::int64_t nonce = 0;
  std::int64_t utime_us = 0;
  std::int64_t tick = 0;
  std::string robot_id;
  std::string role;
  std::string mode;
  std::vector<std::pair<std::string, double>> mode_time_s;  // accumulated sensor time per mode
  std::optional<Vec2> goal;
  std::vector<Vec2> path;
  bool path_feasible = false;
  double path_cost = 0.0;
  std::int64_t planner_cycles = 0;
  std::optional<Vec2> prediction;
  std::string prediction_pattern;
  bool sees_other = false;
  double first_sighting_s = -1.0;
  double turn_rate_cmd_rps = 0.0;
  double max_turn_rate_jump_rps = 0.0;
  FrameCounters counters;
  std::vector<TaskStatus> tasks;
};

}  // namespace pe::agent
