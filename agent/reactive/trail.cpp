#include "agent/reactive/trail.hpp"

namespace pe::agent {

Trail::Trail(double spacing_m, std::size_t points) : spacing_m_(spacing_m), points_(points) {}

void Trail::Record(const Vec2& position) {
  if (!trail_.empty() && (position - trail_.back()).norm() < spacing_m_) return;
  trail_.push_back(position);
  if (trail_.size() > points_) trail_.pop_front();
}

std::optional<Vec2> Trail::PointBack(const Vec2& position, double distance_m) const {
  double walked = 0.0;
  Vec2 from = position;
  for (auto it = trail_.rbegin(); it != trail_.rend(); ++it) {
    walked += (*it - from).norm();
    from = *it;
    if (walked >= distance_m) return *it;
  }
  return std::nullopt;
}

}  // namespace pe::agent
