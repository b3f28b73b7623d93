#include "agent/reactive/pure_pursuit.hpp"

#include <algorithm>
#include <cmath>

namespace pe::agent {
namespace {

constexpr double kTurnInPlaceRad = kPi / 3.0;
// Turn-rate gain for turning in place [1/s]: a 60-degree error turns at about 3 rad/s.
constexpr double kSpinGain = 3.0;
// Driving backwards goes at this share of the speed (no range sensor looks back).
constexpr double kReverseShare = 0.5;

double MaxTurnRate(const DriveGeometry& g) { return 2.0 * g.max_wheel_speed_mps / g.wheel_base_m; }

}  // namespace

Vec2 CarrotPoint(const Vec2& position, const std::vector<Vec2>& knots, double lookahead_m) {
  if (knots.empty()) return position;
  // The polyline starts at the first knot; the segment from the robot to it counts as part of
  // the path only through the closest-point search.
  double best_d2 = (knots[0] - position).squaredNorm();
  std::size_t best_seg = 0;
  double best_u = 0.0;
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const Vec2 a = knots[i];
    const Vec2 ab = knots[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((position - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d2 = (a + u * ab - position).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_seg = i;
      best_u = u;
    }
  }
  double remaining = lookahead_m;
  Vec2 p = knots[best_seg];
  if (best_seg + 1 < knots.size()) p += best_u * (knots[best_seg + 1] - knots[best_seg]);
  for (std::size_t i = best_seg; i + 1 < knots.size(); ++i) {
    const Vec2 next = knots[i + 1];
    const double len = (next - p).norm();
    if (len >= remaining) return p + (next - p) * (remaining / len);
    remaining -= len;
    p = next;
  }
  return knots.back();
}

Twist PurePursuit(const Pose2& pose, const std::vector<Vec2>& knots, double lookahead_m,
                  const DriveGeometry& g) {
  if (knots.empty()) return {};
  return SteerToCarrot(pose, CarrotPoint(pose.position(), knots, lookahead_m), g);
}

double BearingOff(const Pose2& pose, const Vec2& point) {
  const Vec2 to = point - pose.position();
  return WrapAngle(std::atan2(to.y(), to.x()) - pose.theta);
}

Twist SteerToCarrot(const Pose2& pose, const Vec2& carrot, const DriveGeometry& g) {
  const Vec2 to = carrot - pose.position();
  const double dist = to.norm();
  if (dist < 1e-6) return {};
  const double alpha = BearingOff(pose, carrot);
  const double w_max = MaxTurnRate(g);
  if (std::abs(alpha) > kTurnInPlaceRad) return {0.0, std::clamp(kSpinGain * alpha, -w_max, w_max)};
  const double v = g.max_wheel_speed_mps;
  return {v, std::clamp(v * 2.0 * std::sin(alpha) / dist, -w_max, w_max)};
}

Twist ReversePursuit(const Pose2& pose, const Vec2& target, const DriveGeometry& g) {
  // The robot turned round is driving forwards: its twist, with the speed reversed (the turn
  // rate is the same for both headings).
  const Pose2 flipped{pose.x, pose.y, WrapAngle(pose.theta + kPi)};
  const Twist t = PurePursuit(flipped, {target}, 0.0, g);
  if (t.v_mps == 0.0) return t;
  return {-kReverseShare * t.v_mps, kReverseShare * t.omega_rps};
}

Twist SteerToHeading(const Pose2& pose, double heading_rad, const DriveGeometry& g) {
  const double err = WrapAngle(heading_rad - pose.theta);
  const double w_max = MaxTurnRate(g);
  const double w = std::clamp(kSpinGain * err, -w_max, w_max);
  if (std::abs(err) > kTurnInPlaceRad) return {0.0, w};
  return {g.max_wheel_speed_mps, w};
}

}  // namespace pe::agent
