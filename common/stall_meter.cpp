#include "common/stall_meter.hpp"

#include <algorithm>
#include <cassert>

namespace pe {

StallMeter::StallMeter(double top_speed_mps, double window_s, double min_share)
    : window_s_(window_s), min_distance_m_(min_share * top_speed_mps * window_s) {
  assert(top_speed_mps > 0.0 && window_s > 0.0 && min_share >= 0.0 && min_share <= 1.0);
}

void StallMeter::Add(double t_s, const Vec2& position, bool holding) {
  if (!started_) {
    started_ = true;
    first_t_s_ = t_s;
  }
  assert(t_s >= last_t_s_);
  last_t_s_ = t_s;
  if (holding) last_hold_s_ = t_s;
  history_.push_back({t_s, position});
  stalled_now_ = false;
  // The reference is the newest sample at least one window old.
  while (history_.size() >= 2 && t_s - history_[1].t_s >= window_s_ - 1e-9) history_.pop_front();
  const Sample& ref = history_.front();
  if (t_s - ref.t_s < window_s_ - 1e-9) return;  // less than a window seen yet
  if (last_hold_s_ >= ref.t_s) return;           // the window overlaps a hold
  if ((position - ref.position).norm() >= min_distance_m_) return;
  stalled_now_ = true;
  const double from = std::max(ref.t_s, covered_until_s_);
  stalled_s_ += std::max(0.0, t_s - from);
  covered_until_s_ = t_s;
}

}  // namespace pe
