#pragma once
// Stuck: while the robot is trying to move (any wheel commanded) it has moved less than
// `distance_m` over the last `window_s` of sensor time. A level signal that the behaviour layer
// consumes.

#include <deque>

#include "common/geometry.hpp"

namespace pe::agent {

class StuckDetector {
 public:
  StuckDetector(double window_s, double distance_m);
  // trying_to_move: the desired (pre-avoidance) command is not zero. Not trying clears
  // the history. Returns the stuck level.
  bool Update(double now_s, const Vec2& position, bool trying_to_move);
  bool stuck() const { return stuck_; }
  // The robot set off the other way (its plan turned round: a dead end found ahead). The window
  // starts again from here, at most once per window: a U-turn is progress, not being stuck (it
  // fired the detector when the robot had driven into a pocket for a second before seeing it
  // closed), while a plan that keeps turning round is still found stuck within two windows.
  void Restart(double now_s);

 private:
  struct Sample {
    double t_s;
    Vec2 position;
  };
  double window_s_;
  double distance_m_;
  std::deque<Sample> history_;
  bool stuck_ = false;
  double restarted_s_ = -1e300;
};

}  // namespace pe::agent
