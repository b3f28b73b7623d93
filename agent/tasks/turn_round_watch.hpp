#pragma once
// Turning round: the way the robot is steering to (its carrot on the path) points back along the
// way it came, more than `angle_rad` off its direction of travel. The stuck detector takes the
// moment it starts as a new attempt (a dead end found ahead, or a new goal behind), not as being
// stuck.
//
// The direction of travel comes from the robot's own trail, not from the last tick's plan: a plan
// that swings round over several ticks (through a sideways knot while the map fills in) turns the
// robot round as surely as one that flips in a single tick.

#include "agent/reactive/trail.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

class TurnRoundWatch {
 public:
  // travel_m: the length of trail over which the direction of travel is taken.
  TurnRoundWatch(double angle_rad, double travel_m);

  // This frame's position and the point the robot steers to. True on the frame the robot starts
  // turning round; false while it keeps turning and until its way ahead agrees with its travel
  // again.
  bool Update(const Vec2& position, const Vec2& steer_to, const Trail& trail);
  // Not following a path: the next turn round counts afresh.
  void Reset() { turning_ = false; }

 private:
  double cos_angle_;
  double travel_m_;
  bool turning_ = false;
};

}  // namespace pe::agent
