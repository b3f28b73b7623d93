#pragma once
// A scenario: which map, which robots where, the evader's goal, the clock and the sensors. This is
// the one place that documents the scenario file's settings (all SI, units in the names):
//
//   map: ../arena.yaml          required; map YAML, relative to the scenario file
//   seed: 1                     episode seed, 0..2^63-1, default 1 (pe_sim --seed overrides)
//   tick_hz: 20                 [Hz] sensor frames and motor commands, 1..1000, default 20
//   physics_substeps: 4         physics steps per tick, 1..100, default 4
//   time_limit_s: 120           [s] episode length limit, 0.1..86400, default 120
//   intent: goal                the evader's intent: goal (reaching the goal wins) | survive
//                               (no goal win: it only has to last the time limit, outcome
//                               timeout; agents get behaviour.evader_intent: survive), default goal
//   goal:                       required: the evader's goal (not a win under intent: survive)
//     x_m, y_m                  [m] required, world frame, inside the map
//     radius_m                  [m] 0.001..100, default 0.3048 (12 in)
//   sensors:                    optional mapping; every field optional
//     range_angles_deg          [deg] three angles, centre/left/right relative to the heading,
//                               each in [-180, 180], default [0, 45, -45]
//     range_max_m               [m] three ranges in (0, 100], default [0.3048, 0.4572, 0.4572]
//     vision_fov_deg            [deg] 1..360, default 360
//     vision_rays               1..4096, default 180
//     vision_range_m            [m] 0.01..1000, default 6.096 (240 in)
//   robots:                     required list: exactly one pursuer, at least one evader
//     - id: P1                  required, 1..16 upper-case letters or digits, unique
//       role: pursuer           required: pursuer | evader
//       start: {x_m, y_m, theta_deg}   required x_m, y_m [m]; theta_deg [deg] in [-360, 360],
//                               default 0; the footprint must lie in free space
//       length_m: 0.4572        [m] apex to base, 0.01..10, default 0.4572 (18 in)
//       base_m: 0.3048          [m] base width = wheel base, 0.01..10, default 0.3048 (12 in)
//       max_wheel_speed_mps     [m/s] 0.001..100, default 0.762 (30 in/s)
//
// LoadScenario checks the file on its own; CheckScenarioOnMap checks it against the map (starts
// and goal inside, starts not overlapping obstacles or each other). pe_sim runs both.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe {

enum class Role { kPursuer, kEvader };
const char* RoleName(Role role);  // "pursuer" | "evader"

enum class EvaderIntent { kGoal, kSurvive };
const char* IntentName(EvaderIntent intent);  // "goal" | "survive"

struct RobotSpec {
  std::string id;
  Role role = Role::kPursuer;
  Pose2 start;  // theta in radians
  TriangleShape shape;
  double max_wheel_speed_mps = 30.0 * kMetresPerInch;
};

struct GoalSpec {
  Vec2 position = Vec2::Zero();
  double radius_m = 12.0 * kMetresPerInch;
};

struct SensorSpec {
  std::array<double, 3> range_angles_rad = {0.0, DegToRad(45.0), DegToRad(-45.0)};
  std::array<double, 3> range_max_m = {12.0 * kMetresPerInch, 18.0 * kMetresPerInch,
                                       18.0 * kMetresPerInch};
  double vision_fov_rad = 2.0 * kPi;
  int vision_rays = 180;
  double vision_range_m = 240.0 * kMetresPerInch;
};

struct Scenario {
  std::string path;      // the scenario file as given
  std::string text;      // its full text (for provenance)
  std::string map_path;  // resolved map YAML path
  std::uint64_t seed = 1;
  double tick_hz = 20.0;
  int physics_substeps = 4;
  double time_limit_s = 120.0;
  EvaderIntent intent = EvaderIntent::kGoal;
  GoalSpec goal;
  SensorSpec sensors;
  std::vector<RobotSpec> robots;

  double tick_s() const { return 1.0 / tick_hz; }
  int pursuer_index() const;  // the (only) pursuer
  int first_evader_index() const;
};

// Reads and validates a scenario file; throws InputError naming the file and field.
Scenario LoadScenario(const std::string& path);

// The scenario as a file LoadScenario reads back to the same settings (full double precision; the
// map as an absolute path, so that the file may live anywhere). Comments are not kept.
std::string ScenarioToYaml(const Scenario& scenario);

// Checks starts and goal against the map; throws InputError naming the scenario file and field,
// e.g. "s.yaml: robots[1].start: the robot's footprint overlaps an obstacle at (1.23, 4.56)".
void CheckScenarioOnMap(const Scenario& scenario, const OccupancyGrid& grid);

}  // namespace pe
