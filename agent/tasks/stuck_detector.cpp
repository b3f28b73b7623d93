#include "agent/tasks/stuck_detector.hpp"

namespace pe::agent {

StuckDetector::StuckDetector(double window_s, double distance_m)
    : window_s_(window_s), distance_m_(distance_m) {}

void StuckDetector::Restart(const Vec2& position) {
  if (restarted_ && (position - restarted_at_).norm() < distance_m_) return;
  restarted_ = true;
  restarted_at_ = position;
  history_.clear();
  stuck_ = false;
}

bool StuckDetector::Update(double now_s, const Vec2& position, bool trying_to_move) {
  if (!trying_to_move) {
    history_.clear();
    stuck_ = false;
    return stuck_;
  }
  history_.push_back({now_s, position});
  // Keep the newest sample that is at least one window old as the reference.
  while (history_.size() >= 2 && now_s - history_[1].t_s >= window_s_) history_.pop_front();
  const Sample& ref = history_.front();
  stuck_ = now_s - ref.t_s >= window_s_ - 1e-9 && (position - ref.position).norm() < distance_m_;
  return stuck_;
}

}  // namespace pe::agent
