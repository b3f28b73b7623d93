#pragma once
// The firmware's blackboard: what the tasks share, written and read in the scheduler's fixed
// order (sensing, mapping, behaviour, planner, motor control, telemetry). Plain data.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agent/hal/motor_command.hpp"
#include "agent/hal/sensor_frame.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {

// The other robot seen at one frame: the mean of its ray hit points, pushed into its body.
struct Sighting {
  double t_s = 0.0;  // sensor time
  Vec2 position = Vec2::Zero();
  std::string robot_id;
  RobotClass robot_class = RobotClass::kNone;
  int rays = 0;  // how many rays hit it
};

// What the behaviour layer decided (the mode/goal seam).
struct BehaviourDecision {
  std::string mode = "idle";
  std::optional<Vec2> goal;
  bool flee = false;           // the planner should reward an immediate turn
  std::optional<Vec2> threat;  // flee: where the pursuer was last seen (the turn must hide from it)
  bool random_walk = false;    // reactive wandering overrides the path
  // A deliberate stop (an evader waiting at its hiding point): not a stall (common/stall_meter).
  bool hold = false;
  // Scripted policies drive the wheels directly (open loop); Algorithm 2 still applies when
  // `avoid_obstacles` is set.
  std::optional<WheelSpeeds> open_loop;
  bool avoid_obstacles = true;
  std::optional<Vec2> prediction;  // the pursuer's predicted evader position, for telemetry
  std::string prediction_pattern;
  // When the pursuer expects the evader at `prediction`: now + d_prediction / perceived speed.
  double prediction_target_t_s = 0.0;
};

// One prediction the pursuer made (the summary's record, Fig. 5's crosses).
struct PredictionRecord {
  double t_s = 0.0;
  double target_t_s = 0.0;
  Vec2 point = Vec2::Zero();
};

// A path for motor control to follow (the PathSource seam): knots in world coordinates from
// near the robot to the goal. The planner task writes it; absent means "steer to the goal".
struct PlannedPath {
  std::vector<Vec2> knots;
  bool feasible = true;
  // Where an infeasible path first collides: 0 = at the robot (it cannot turn where it stands, or
  // its first straight is blocked), k = the k-th knot's turn or segment; -1 when feasible.
  int first_blocked_knot = -1;
  bool reverse_first = false;  // drive to knots[1] backwards (no room to turn onto it)
  double cost = 0.0;
  // The map says the robot can turn onto the first segment and drive it: feasible, or blocked
  // only at knot 1 or beyond.
  bool FirstSegmentClear() const { return feasible || first_blocked_knot >= 1; }
  std::int64_t cycles = 0;  // planning cycles run so far
};

struct FrameCounters {
  std::int64_t accepted = 0;
  std::int64_t rejected = 0;  // malformed or wrong-robot frames
  std::int64_t foreign = 0;   // another episode's nonce
  std::int64_t repeated = 0;  // resends answered from the cache
  std::int64_t stale = 0;     // ticks older than the last answered
  // Frames a newer frame replaced in the receive queue before they were served (real time, an
  // agent slower than a tick): never answered, so that the answer is always to the newest frame.
  std::int64_t superseded = 0;
};

struct AgentState {
  // Set by the firmware before the tasks run.
  SensorFrame frame;
  double now_s = 0.0;
  Pose2 pose;

  // Sensing.
  std::vector<Sighting> sightings;  // history, oldest first, one per frame with a sighting
  bool sees_other = false;          // a robot is in sight in the current frame
  double first_sighting_s = -1.0;

  // Mapping: the agent's own belief (unknown counts as free for planning and visibility).
  OccupancyGrid belief;
  // Every cell mapping has marked occupied, in order (occupied is never cleared, so this is
  // bounded by the grid); consumers keep their own cursor (the planner's incremental update).
  std::vector<CellIndex> occupied_log;

  // Behaviour.
  BehaviourDecision behaviour;
  bool stuck = false;  // no progress while trying to move (StuckDetector)
  // Every prediction made (at most one per behaviour run), for the summary; capped.
  std::vector<PredictionRecord> predictions;

  // Planner (optional).
  std::optional<PlannedPath> path;
  std::int64_t planner_cycles = 0;  // planning cycles run so far
  // The planner's view of the behaviour's goal, read by the behaviour on its next run.
  bool target_reached = false;      // within the arrival radius of the goal
  bool target_unreachable = false;  // no feasible path to it for planner.unreachable_after_s

  // Motor control.
  WheelSpeeds wheels;
  double turn_rate_cmd_rps = 0.0;
  double max_turn_rate_jump_rps = 0.0;
  // The same, counting only ticks where both commands came from following the path / goal (no
  // Algorithm 2 override, body guard, random walk or policy): what a switch of best path can cause.
  double max_path_turn_rate_jump_rps = 0.0;
  bool avoidance_active = false;
  bool body_guard_active = false;  // motor control dropped part of a move that would hit the belief
  bool blocked_reflex_active = false;  // the robot was held in place: escape motions

  // Outputs for the driver: set by the telemetry and belief tasks when a message is due.
  bool telemetry_due = false;
  bool belief_due = false;
};

}  // namespace pe::agent
