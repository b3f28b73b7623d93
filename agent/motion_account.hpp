#pragma once
// The agent's own account of how it moved (#14's stall figures), for the summary: how often the
// stuck detector fired (rising edges) and in what circumstances, stalled time by odometry
// (common/stall_meter.hpp) and the intervals the behaviour declared a hold (an evader waiting at
// its hiding point), which tools need to leave out of stalled time measured from ground truth.

#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "agent/state.hpp"
#include "common/stall_meter.hpp"

namespace pe::agent {

// What the robot was doing over the stuck detector's window when it fired: shares of the
// window's ticks (Algorithm 2 overriding, the body guard cutting the move, turning in place
// with no forward command, no feasible path) and where it was.
struct StuckFiring {
  double t_s = 0.0;
  Vec2 position = Vec2::Zero();
  std::string mode;
  double avoidance_share = 0.0;
  double guard_share = 0.0;
  double spin_share = 0.0;
  double infeasible_share = 0.0;
  bool has_goal = false;
  double goal_distance_m = 0.0;
};

// What the robot was doing at the end of each stalled window, in sensor seconds (one tick each):
// the stall figure broken down by cause, for finding and fixing them.
struct StallCauses {
  double random_walk_s = 0.0;
  double turning_in_place_s = 0.0;  // commanded a turn with no forward speed
  double body_guard_s = 0.0;
  double blocked_reflex_s = 0.0;       // held in place, trying escape motions
  double avoidance_s = 0.0;            // Algorithm 2 overrode the command
  double infeasible_at_robot_s = 0.0;  // the best path collides where the robot stands
  double infeasible_path_s = 0.0;      // ... further on
  double no_goal_s = 0.0;              // nothing to go to (stopped on purpose, not a hold)
  double other_s = 0.0;                // moving forward as commanded, yet not getting anywhere
};

class MotionAccount {
 public:
  MotionAccount(double top_speed_mps, double window_s);

  // Once per answered frame, after motor control has run.
  void Update(const AgentState& state);

  int stuck_firings() const { return stuck_firings_; }
  // The first firings (at most 1000) with their circumstances.
  const std::vector<StuckFiring>& firings() const { return firings_; }
  double stalled_s() const { return stall_.stalled_s(); }
  // [start, end] of each hold, in sensor time; the last one may still be open (end = its last
  // frame so far).
  const std::vector<std::pair<double, double>>& holds() const { return holds_; }
  const StallCauses& stall_causes() const { return causes_; }

 private:
  struct Tick {
    double t_s;
    bool avoiding, guarded, spinning, infeasible;
  };
  StuckFiring Describe(const AgentState& state) const;

  void CountCause(const AgentState& state, bool spinning, double dt_s);

  StallMeter stall_;
  StallCauses causes_;
  double last_t_s_ = 0.0;
  double window_s_;
  std::deque<Tick> recent_;  // the last window_s of ticks
  std::vector<StuckFiring> firings_;
  int stuck_firings_ = 0;
  bool was_stuck_ = false;
  bool was_holding_ = false;
  std::vector<std::pair<double, double>> holds_;
};

}  // namespace pe::agent
