#pragma once
// What a robot knows before it starts: its own body and sensors, the world's bounds (not its
// content), the evader's goal, task rates, seed, planner budget and watchdog timeouts.
// The launcher fills an AgentConfig from the scenario and calls Save(); pe_agent calls Load().
//
// YAML layout (every field optional unless marked; defaults are docs/DESIGN.md section 10's):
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
//   planner:
//     every field of planner::PlannerSettings under its own name, with its range and default
//     (agent/planner/settings.hpp): population 16, collision_weight (C_w) 10, arc_weight (A_w)
//     0.02, penetration_weight (P_w) 1, flee_knots 2, the operator rates, clearance_margin_m
//     0.05 (room kept beyond the robot's swept footprint [m]: path following cuts corners by
//     about this much), switch_margin_m 1, max_reverse_m 1, ...; and the agent's own:
//     cycles_per_tick: 25            planning cycles per planner run (budget: cycles), [0, 1e6]
//     time_budget_ms: 5              wall time per planner run (budget: time), [0, 1000]
//     budget: cycles | time          cycles: deterministic (lockstep); time: real-time runs only
//     flee_weight: 2.0               flee: F gets -flee_weight x (apex arc at the first knots)
//                                    [m per m of arc], [0, 100] (docs/DESIGN.md section 10), paid
//                                    only as far as the path hides from the pursuer within
//     flee_horizon_m: 3.048          ... this distance along it [m], (0, 50], and leaves away
//                                    from it (agent/planner/flee_term.hpp)
//     unreachable_after_s: 3         best path colliding this long: goal unreachable, (0, 600]
//   control:
//     lookahead_m: 0.3048            pure-pursuit carrot distance [m], (0, 10]
//     stuck_window_s: 3              stuck: moved less than stuck_distance_m in this window
//     stuck_distance_m: 0.4572       (default: one robot length)
//     random_walk_s: 3               how long a stuck robot walks at random, (0, 600]
//     circle_radius_m: 1.0           turn radius of --policy circle [m], [0.2, 100]
//     turn_accel_rps2: 40            path following: largest change of commanded turn rate per
//                                    second [rad/s^2], (0, 1e4] (2 rad/s per tick at 20 Hz; keeps
//                                    a switch of best path from jerking the robot)
//     blocked_reflex: true           held in place while commanded to move: try escape motions
//   behaviour:                       the paper's behaviour layers (agent/behaviour/)
//     prediction: true               pursuer: Algorithm 4 (false: pursue the last sighting)
//     smart_seeding: true            pursuer: seeds round the last sighting (false: explore)
//     intercept: true                pursuer in sight: head for the intercept point on the
//                                    predicted shape (false: the paper's d_prediction ahead)
//     flee: true                     evader: flee mode (false: straight to evade when seen)
//     evade: true                    evader: evade mode (false: back to the goal once unseen)
//     explore_seeds: 256             Algorithm 3 seeds per choice (explore, evade), [1, 4096]
//     seed_rays: 180                 rays per seed, [4, 3600]
//     seed_range_m: 6.096            ray length cap [m] (vision range), (0, 100]
//     smart_seeds: 64                smart seeding: seeds per choice, [1, 4096]
//     smart_radius_m: 1.524          smart seeding: seeds within this of the last sighting [m],
//                                    (0, 10]
//     track_window_s: 2              prediction: track window delta t [s], (0, 30]
//     prediction_min_time_s: 1       d_prediction_min = perceived speed x this [s], (0, 10]
//     rechoose_hz: 2                 at most this many seed choices per second, (0, 20]
//     sight_lost_s: 0.25             out of sight this long: sight is lost [s], [0, 5]
//     smart_seeding_timeout_s: 10    smart seeding gives up after this [s], (0, 120]
//     resume_after_s: 5              evader: unseen this long: back to the goal [s], (0, 120]
//     evade_radius_m: 0              evader: hiding points within this [m], 0 = anywhere, [0, 100]
//     unknown_weight: 0.5            pursuer explore: weight of the unknown area near a seed
//                                    (agent/behaviour/pursuer.hpp), [0, 10]
//     explore_min_hop_m: 1.5         pursuer explore: a new seed lies at least this far off [m],
//                                    [0, 100]
//     score_change: 0.1              both: relative score change of the kept seed (explore,
//                                    hiding point) that re-chooses it, (0, 1]
//     keep_margin: 0.05              both: a seed re-chosen on a score change must beat the kept
//                                    one by this share, [0, 1]
//     pursuer_kind: paper            pursuer: paper (prediction, smart seeding) | naive (chase
//                                    the sighting, then the last sighting, then Algorithm 3;
//                                    agent/behaviour/naive_pursuer.hpp), default paper
//     evader_intent: goal            evader: goal (go to the goal) | survive (no goal: flee when
//                                    it sees the pursuer, else hide; the launcher sets it from
//                                    the scenario's intent), default goal
//     evader_kind: paper             evader: paper (flee, evade) | direct (runs straight away
//                                    from the last sighting for 3 s, else goal or hold;
//                                    agent/behaviour/direct_evader.hpp), default paper
//   (the behaviours' random walk lasts control.random_walk_s)
//   watchdog:
//     frame_timeout_s: 0.5           no frames this long: command zero, (0, 600]
//     exit_after_silence_s: 10       no frames this long after the first: exit, (0, 86400]
//     startup_timeout_s: 60          no first frame this long: exit, (0, 86400]

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "agent/planner/settings.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

enum class Role { kPursuer, kEvader };
enum class PlannerBudget { kCycles, kTime };
enum class PursuerKind { kPaper, kNaive };
enum class EvaderIntent { kGoal, kSurvive };
enum class EvaderKind { kPaper, kDirect };

std::string RoleName(Role role);
std::string BudgetName(PlannerBudget budget);
std::string PursuerKindName(PursuerKind kind);
std::string EvaderIntentName(EvaderIntent intent);
std::string EvaderKindName(EvaderKind kind);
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
  // the range of agent/planner/settings.cpp's table.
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
