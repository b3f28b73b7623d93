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

 private:
  struct Sample {
    double t_s;
    Vec2 position;
  };
  double window_s_;
  double distance_m_;
  std::deque<Sample> history_;
  bool stuck_ = false;
};

}  // namespace pe::agent
