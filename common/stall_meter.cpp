#include "common/stall_meter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace pe {
namespace {

// A window over which the heading turned this much turned the robot round.
constexpr double kTurningRoundRad = 2.0 * kPi / 3.0;

}  // namespace

StallMeter::StallMeter(double top_speed_mps, double window_s, double min_share)
    : window_s_(window_s), min_distance_m_(min_share * top_speed_mps * window_s) {
  assert(top_speed_mps > 0.0 && window_s > 0.0 && min_share >= 0.0 && min_share <= 1.0);
}

void StallMeter::Add(double t_s, const Vec2& position, bool holding) {
  AddSample(t_s, position, history_.empty() ? 0.0 : history_.back().heading_rad, holding);
}

void StallMeter::Add(double t_s, const Pose2& pose, bool holding) {
  // Unwrapped: the last sample's heading plus the turn since (the wrap drops the whole turns).
  const double heading_rad =
      history_.empty()
          ? pose.theta
          : history_.back().heading_rad + WrapAngle(pose.theta - history_.back().heading_rad);
  AddSample(t_s, pose.position(), heading_rad, holding);
}

void StallMeter::AddSample(double t_s, const Vec2& position, double heading_rad, bool holding) {
  if (!started_) {
    started_ = true;
    first_t_s_ = t_s;
  }
  assert(t_s >= last_t_s_);
  last_t_s_ = t_s;
  if (holding) last_hold_s_ = t_s;
  history_.push_back({t_s, position, heading_rad});
  stalled_now_ = false;
  // The reference is the newest sample at least one window old.
  while (history_.size() >= 2 && t_s - history_[1].t_s >= window_s_ - 1e-9) history_.pop_front();
  const Sample& ref = history_.front();
  if (t_s - ref.t_s < window_s_ - 1e-9) return;  // less than a window seen yet
  if (last_hold_s_ >= ref.t_s) return;           // the window overlaps a hold
  if ((position - ref.position).norm() >= min_distance_m_) return;
  stalled_now_ = true;
  const double from = std::max(ref.t_s, covered_until_s_);
  const double added = std::max(0.0, t_s - from);
  stalled_s_ += added;
  if (std::abs(heading_rad - ref.heading_rad) >= kTurningRoundRad) stalled_turning_s_ += added;
  covered_until_s_ = t_s;
}

}  // namespace pe
