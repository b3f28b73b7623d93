#pragma once
// Motor control: turns the behaviour's decision into wheel speeds, in this order of precedence:
// a scripted policy's open-loop wheels; the random walk; the planner's path (the PathSource seam:
// state.path); steering straight to the goal; else stop. Algorithm 2 then overrides near
// obstacles (unless the decision turns it off). Also feeds the stuck detector and keeps the
// turn-rate figures for telemetry. Turning round goes on an arc where the map leaves room for it
// (reactive/turn_arc.hpp). Path following is slew-limited in turn rate
// (control.turn_accel_rps2), so that a switch to a new best path does not jerk the robot;
// Algorithm 2, the random walk and policies are not (they must react at once). Last, every
// command but a policy's keeps the body's corners off known obstacles (reactive/body_guard.hpp).
// The walk itself is reactive/random_walk.hpp. A robot held by something it does not know gets
// out by reactive/blocked_reflex.hpp.

#include "agent/config.hpp"
#include "agent/diff_drive.hpp"
#include "agent/reactive/blocked_reflex.hpp"
#include "agent/reactive/random_walk.hpp"
#include "agent/reactive/trail.hpp"
#include "agent/task.hpp"
#include "agent/tasks/stuck_detector.hpp"
#include "agent/tasks/turn_round_watch.hpp"

namespace pe::agent {

class MotorControlTask : public Task {
 public:
  // period_s: the task's own period, over which Algorithm 2 spreads its per-tick turn.
  MotorControlTask(const AgentConfig& config, double period_s);
  std::string Name() const override { return "motor_control"; }
  void Run(AgentState& state) override;

 private:
  // The twist towards the carrot; a turn in place becomes an arc where the map leaves room.
  Twist SteerForward(const AgentState& state, const Vec2& carrot) const;

  DriveGeometry geometry_;
  TriangleShape footprint_;
  double period_s_;
  double lookahead_m_;
  double max_turn_step_rps_;    // path following: largest turn-rate change per run
  double turn_radius_m_;        // turning round on an arc; 0: in place
  double tight_turn_radius_m_;  // the arc tried next where the first has no room; 0: none
  StuckDetector stuck_;
  Trail trail_;
  TurnRoundWatch turn_round_;
  RandomWalk walk_;
  BlockedReflex reflex_;
  bool blocked_reflex_;
  bool have_last_turn_ = false;
  bool last_was_path_ = false;  // the last command came from path/goal following, unmodified
};

}  // namespace pe::agent
