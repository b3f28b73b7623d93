#pragma once
// What a robot knows before it starts: its own body and sensors, the world's bounds (not its
// content), the evader's goal, task rates, seed, planner budget and watchdog timeouts.
// The launcher fills an AgentConfig from the scenario and calls Save(); pe_agent calls Load().
//
// YAML layout: one mapping per section (robot, sensors, world, goal, timing, planner, control,
// behaviour, watchdog) and the top-level seed. Every setting's key, unit, range, default and
// meaning is defined once, in agent/settings_schema.cpp (`pe_agent --print-settings-table agent`
// prints them; docs/DESIGN.md section 13 is that table). The defaults below must equal the
// schema's (tested); robot.id and robot.role are required, the goal is the evader's only.

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "agent/planner/settings.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

// The settings schema (agent/settings_schema.cpp) names these enums' values in declaration order.
enum class Role { kPursuer, kEvader };
enum class PlannerBudget { kCycles, kTime };
enum class PursuerKind { kPaper, kNaive };
enum class EvaderIntent { kGoal, kSurvive };
enum class EvaderKind { kPaper, kDirect };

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
  // The planner library's own settings (population, weights C_w, A_w, P_w, flee knots, operator
  // rates, margin, ...), each read from and printed to this section under its field name, with
  // the range and default of agent/planner/settings.cpp's table.
  planner::PlannerSettings settings;
  int cycles_per_tick = 25;
  double time_budget_ms = 5.0;
  PlannerBudget budget = PlannerBudget::kCycles;
  double flee_weight = 2.0;
  double flee_horizon_m = 120.0 * kMetresPerInch;
  double unreachable_after_s = 3.0;
};

struct BehaviourConfig {
  bool prediction = true;
  bool smart_seeding = true;
  bool intercept = true;
  bool flee = true;
  bool evade = true;
  int explore_seeds = 256;
  int seed_rays = 180;
  double seed_range_m = 240.0 * kMetresPerInch;
  int smart_seeds = 64;
  double smart_radius_m = 60.0 * kMetresPerInch;
  double track_window_s = 2.0;
  double prediction_min_time_s = 1.0;
  double rechoose_hz = 2.0;
  double sight_lost_s = 0.25;
  double smart_seeding_timeout_s = 10.0;
  double resume_after_s = 5.0;
  double evade_radius_m = 0.0;
  double unknown_weight = 0.5;     // pursuer explore: weight of unknown area near a seed
  double explore_min_hop_m = 1.5;  // pursuer explore: a new seed at least this far off [m]
  double score_change = 0.1;       // both: relative score change that re-chooses the seed
  double keep_margin = 0.05;       // both: a re-chosen seed must beat the kept one by this share
  PursuerKind pursuer_kind = PursuerKind::kPaper;
  EvaderIntent evader_intent = EvaderIntent::kGoal;
  EvaderKind evader_kind = EvaderKind::kPaper;
};

struct ControlConfig {
  double lookahead_m = 12.0 * kMetresPerInch;
  double stuck_window_s = 3.0;
  double stuck_distance_m = 18.0 * kMetresPerInch;
  double random_walk_s = 3.0;
  double circle_radius_m = 1.0;  // --policy circle
  double turn_accel_rps2 = 40.0;
  double turn_radius_m = 0.12;  // turning round on an arc (reactive/turn_arc.hpp); 0: in place
  double tight_turn_radius_m = 0.10;  // the arc tried where the first has no room; 0: none
  bool blocked_reflex = true;
};

struct WatchdogConfig {
  double frame_timeout_s = 0.5;
  double exit_after_silence_s = 10.0;
  double startup_timeout_s = 60.0;
  // Command zero when frames stop for frame_timeout_s. The stop answers the last tick, so in
  // lockstep, where the simulator may still be waiting for that tick's lost answer, it would be
  // taken for the answer and change the episode; the launcher turns it off there (time does not
  // move while the simulator waits, so nothing needs stopping).
  bool stop_on_silence = true;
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
  BehaviourConfig behaviour;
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
