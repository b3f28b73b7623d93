#include "agent/tasks/turn_round_watch.hpp"

#include <cmath>

namespace pe::agent {

TurnRoundWatch::TurnRoundWatch(double angle_rad, double travel_m)
    : cos_angle_(std::cos(angle_rad)), travel_m_(travel_m) {}

bool TurnRoundWatch::Update(const Vec2& position, const Vec2& steer_to, const Trail& trail) {
  const std::optional<Vec2> back = trail.PointBack(position, travel_m_);
  const Vec2 ahead = steer_to - position;
  if (!back || ahead.squaredNorm() < 1e-12) {
    // No direction of travel yet (just started, or backing off along the trail) or nothing
    // ahead: no evidence either way, so the state stays.
    return false;
  }
  const Vec2 travel = position - *back;
  const bool opposed = ahead.dot(travel) < cos_angle_ * ahead.norm() * travel.norm();
  const bool started = opposed && !turning_;
  turning_ = opposed;
  return started;
}

}  // namespace pe::agent
