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
  // The robot at `position` set off the other way (its plan turned round: a dead end found ahead,
  // or a new goal behind it). The window starts again from here when the robot has moved at least
  // `distance_m` since the last restart: a U-turn after progress is a new attempt, not being
  // stuck, while a plan that keeps turning round on the spot is still found stuck within a window
  // of its first restart.
  void Restart(const Vec2& position);

 private:
  struct Sample {
    double t_s;
    Vec2 position;
  };
  double window_s_;
  double distance_m_;
  std::deque<Sample> history_;
  bool stuck_ = false;
  bool restarted_ = false;
  Vec2 restarted_at_ = Vec2::Zero();
};

}  // namespace pe::agent
