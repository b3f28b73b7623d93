#pragma once
// Motor control: turns the behaviour's decision into wheel speeds, in this order of precedence:
// a scripted policy's open-loop wheels; the random walk; the planner's path (the PathSource seam:
// state.path); steering straight to the goal; else stop. Algorithm 2 then overrides near
// obstacles (unless the decision turns it off). Also feeds the stuck detector and keeps the
// turn-rate figures for telemetry. Path following is slew-limited in turn rate
// (control.turn_accel_rps2), so that a switch to a new best path does not jerk the robot;
// Algorithm 2, the random walk and policies are not (they must react at once). Last, every
// command but a policy's keeps the body's corners off known obstacles (GuardBody): the simulator,
// like a bumper, refuses a whole move that would overlap one, and a rear corner on an edge (which
// no range sensor sees) froze the robot.

#include <deque>
#include <optional>
#include <random>

#include "agent/config.hpp"
#include "agent/diff_drive.hpp"
#include "agent/task.hpp"
#include "agent/tasks/stuck_detector.hpp"

namespace pe::agent {

class MotorControlTask : public Task {
 public:
  // period_s: the task's own period, over which Algorithm 2 spreads its per-tick turn.
  MotorControlTask(const AgentConfig& config, double period_s);
  std::string Name() const override { return "motor_control"; }
  void Run(AgentState& state) override;

 private:
  Twist RandomWalk(const AgentState& state);
  // A command whose next footprint would overlap a known obstacle (while the present one does not)
  // loses its turn, else its forward speed, whichever leaves it free.
  WheelSpeeds GuardBody(const AgentState& state, const WheelSpeeds& wheels) const;
  // Where the robot was `distance_m` back along its trail, if the trail is that long.
  std::optional<Vec2> TrailPointBack(const Vec2& position, double distance_m) const;
  void RecordTrail(const Vec2& position);

  DriveGeometry geometry_;
  TriangleShape footprint_;
  double period_s_;
  double lookahead_m_;
  double max_turn_step_rps_;  // path following: largest turn-rate change per run
  StuckDetector stuck_;
  std::mt19937_64 rng_;
  double walk_heading_rad_ = 0.0;
  double walk_change_s_ = -1.0;  // when to draw the next random heading (< 0: walk not started)
  bool backing_up_ = false;
  std::optional<Vec2> back_up_to_;  // the trail point the walk backs off to
  std::deque<Vec2> trail_;          // recent positions, newest last, a few cm apart
  bool have_last_turn_ = false;
  bool last_was_path_ = false;  // the last command came from path/goal following, unmodified
};

}  // namespace pe::agent
