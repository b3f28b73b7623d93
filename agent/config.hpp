#pragma once
// What a robot knows before it starts: its own body and sensors, the world's bounds (not its
// content), the evader's goal, task rates, seed, planner budget and watchdog timeouts.
// The launcher fills an AgentConfig from the scenario and calls Save(); pe_agent calls Load().
//
// YAML layout (every field optional unless marked; defaults are DESIGN.md section 10's):
//   robot:
//     id: "pursuer"                  required; the robot's id, channel suffix
//     role: pursuer | evader         required
//     length_m: 0.4572               apex to base [m], (0, 5]
//     base_m: 0.3048                 base width = wheel base [m], (0, 5]
//     max_wheel_speed_mps: 0.762     [m/s], (0, 20]
//   sensors:
//     range_centre: {angle_deg: 0, max_m: 0.3048}     mounting angle [deg] in [-180, 180],
//     range_left:   {angle_deg: 45, max_m: 0.4572}    max range [m] in (0, 10]; defaults as
//     range_right:  {angle_deg: -45, max_m: 0.4572}   common/scenario.hpp's
//     vision_fov_deg: 360            (0, 360]
//     vision_rays: 180               [1, 4096]
//     vision_range_m: 6.096          (0, 100]
//   world:
//     width_m: 15.24, height_m: 15.24   (0, 1000]
//     resolution_m: 0.0254              [0.001, 1]
//     origin_x_m: 0, origin_y_m: 0      [-1e4, 1e4]
//   goal:                            evader only (required for it, refused for the pursuer)
//     x_m, y_m                       required, [-1e4, 1e4]
//     radius_m: 0.3048               (0, 100]
//   timing:                          all rates in Hz of sensor time, (0, 1000]
//     tick_hz: 20, sensing_hz: 20, mapping_hz: 20, behaviour_hz: 20, planner_hz: 20,
//     motor_hz: 20, telemetry_hz: 5, belief_hz: 1
//   seed: 1                          unsigned 64-bit
//   planner: {population: 16, cycles_per_tick: 25, time_budget_ms: 5}   [1, 4096], [0, 1e6],
//                                                                       [0, 1000]
//   control:
//     lookahead_m: 0.6096            pure-pursuit carrot distance [m], (0, 10]
//     stuck_window_s: 3              stuck: moved less than stuck_distance_m in this window
//     stuck_distance_m: 0.4572       (default: one robot length)
//     random_walk_s: 3               how long a stuck robot walks at random, (0, 600]
//     circle_radius_m: 1.0           turn radius of --policy circle [m], [0.2, 100]
//   watchdog:
//     frame_timeout_s: 0.5           no frames this long: command zero, (0, 600]
//     exit_after_silence_s: 10       no frames this long after the first: exit, (0, 86400]
//     startup_timeout_s: 60          no first frame this long: exit, (0, 86400]

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "common/geometry.hpp"

namespace pe::agent {

enum class Role { kPursuer, kEvader };

std::string RoleName(Role role);
// Throws InputError naming `where` for anything but "pursuer" or "evader".
Role ParseRole(const std::string& name, const std::string& where);

struct RangeSensorConfig {
  double angle_deg = 0.0;
  double max_m = 0.0;
};

struct VisionConfig {
  double fov_deg = 360.0;
  int rays = 180;
  double range_m = 240.0 * kMetresPerInch;
};

struct WorldConfig {
  double width_m = 600.0 * kMetresPerInch;
  double height_m = 600.0 * kMetresPerInch;
  double resolution_m = kMetresPerInch;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
};

struct GoalConfig {
  double x_m = 0.0;
  double y_m = 0.0;
  double radius_m = 12.0 * kMetresPerInch;
};

struct TimingConfig {
  double tick_hz = 20.0;
  double sensing_hz = 20.0;
  double mapping_hz = 20.0;
  double behaviour_hz = 20.0;
  double planner_hz = 20.0;
  double motor_hz = 20.0;
  double telemetry_hz = 5.0;
  double belief_hz = 1.0;
};

struct PlannerConfig {
  int population = 16;
  int cycles_per_tick = 25;
  double time_budget_ms = 5.0;
};

struct ControlConfig {
  double lookahead_m = 24.0 * kMetresPerInch;
  double stuck_window_s = 3.0;
  double stuck_distance_m = 18.0 * kMetresPerInch;
  double random_walk_s = 3.0;
  double circle_radius_m = 1.0;  // --policy circle
};

struct WatchdogConfig {
  double frame_timeout_s = 0.5;
  double exit_after_silence_s = 10.0;
  double startup_timeout_s = 60.0;
};

struct AgentConfig {
  std::string robot_id;
  Role role = Role::kPursuer;
  TriangleShape footprint;  // 18 x 12 in by default
  double max_wheel_speed_mps = 30.0 * kMetresPerInch;
  // Range sensors, indexed kRangeCentre, kRangeLeft, kRangeRight.
  std::array<RangeSensorConfig, 3> range_sensors{{{0.0, 12.0 * kMetresPerInch},
                                                  {45.0, 18.0 * kMetresPerInch},
                                                  {-45.0, 18.0 * kMetresPerInch}}};
  VisionConfig vision;
  WorldConfig world;
  std::optional<GoalConfig> goal;  // the evader's goal; absent for the pursuer
  TimingConfig timing;
  std::uint64_t seed = 1;
  PlannerConfig planner;
  ControlConfig control;
  WatchdogConfig watchdog;
};

// Reads and validates a configuration; throws InputError naming the file and field.
AgentConfig LoadAgentConfig(const std::string& file);
// Parses YAML text (for tests); `file` only names the source in messages.
AgentConfig ParseAgentConfig(const std::string& yaml_text, const std::string& file);
// Writes every field (full double precision, so Load(Save(c)) == c). Throws InputError when the
// file cannot be written.
void SaveAgentConfig(const AgentConfig& config, const std::string& file);
std::string AgentConfigToYaml(const AgentConfig& config);

}  // namespace pe::agent
