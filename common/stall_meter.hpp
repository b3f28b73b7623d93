#pragma once
// Stalled time (#14): a robot is stalled over any `window_s` window whose net displacement is
// under `min_share` of its top speed times the window, whatever was commanded. Stalled time is
// the measure of the union of such windows. Windows that overlap a declared hold (an evader
// waiting at its hiding point) do not count. Fed in time order, one sample per tick; both the
// agent's summary (odometry) and pe_experiment (ground truth) use it.
//
// Fed poses, it also says how much of that time came from windows over which the heading turned
// by 120 degrees or more: turning round where the robot stands (a dead end, a plan that points
// back), which costs about 1.2 s of stalled time however fast the turn, against being held or
// dithering.

#include <deque>

#include "common/geometry.hpp"

namespace pe {

class StallMeter {
 public:
  // top_speed_mps > 0; window_s > 0; min_share in [0, 1].
  explicit StallMeter(double top_speed_mps, double window_s = 1.0, double min_share = 0.2);

  // holding: the robot declares a hold at t_s (a deliberate stop that is not a stall).
  void Add(double t_s, const Vec2& position, bool holding = false);
  void Add(double t_s, const Pose2& pose, bool holding = false);

  double stalled_s() const { return stalled_s_; }
  // The part of stalled_s() added by windows over which the heading turned by 120 degrees or more
  // (poses fed only).
  double stalled_turning_s() const { return stalled_turning_s_; }
  // The window ending at the last sample stalled (and overlapped no hold).
  bool stalled_now() const { return stalled_now_; }
  double observed_s() const { return last_t_s_ - first_t_s_; }

 private:
  struct Sample {
    double t_s;
    Vec2 position;
    double heading_rad;  // unwrapped: the first heading plus the turns since
  };
  void AddSample(double t_s, const Vec2& position, double heading_rad, bool holding);
  double window_s_;
  double min_distance_m_;
  std::deque<Sample> history_;
  double last_hold_s_ = -1e300;
  double covered_until_s_ = -1e300;  // stalled time is counted up to here
  double stalled_s_ = 0.0;
  double stalled_turning_s_ = 0.0;
  double first_t_s_ = 0.0;
  double last_t_s_ = 0.0;
  bool started_ = false;
  bool stalled_now_ = false;
};

}  // namespace pe
