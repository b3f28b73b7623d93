#include "agent/reactive/random_walk.hpp"

#include <algorithm>
#include <cmath>

#include "agent/reactive/pure_pursuit.hpp"

namespace pe::agent {
namespace {

// The random walk holds a heading for 1-3 s of sensor time, then draws a new one.
constexpr double kWalkMinHoldS = 1.0;
constexpr double kWalkMaxHoldS = 3.0;
// ... after backing off along the robot's own trail for this far (or this long at most), at this
// share of full speed.
constexpr double kWalkBackUpM = 24.0 * kMetresPerInch;
constexpr double kWalkBackUpMaxS = 2.5;
constexpr double kWalkBackUpSpeed = 0.5;
constexpr double kWalkBackUpReachedM = 1.0 * kMetresPerInch;
// Without a trail (just started), back off straight for this long.
constexpr double kWalkBackUpBlindS = 0.75;

}  // namespace

RandomWalk::RandomWalk(const DriveGeometry& geometry, std::uint64_t seed)
    : geometry_(geometry), rng_(seed) {}

Twist RandomWalk::Step(const Pose2& pose, double now_s, const Trail& trail) {
  const double v_back = kWalkBackUpSpeed * geometry_.max_wheel_speed_mps;
  if (change_s_ < 0.0) {
    // A fresh walk starts by backing off: a robot wedged apex-first against a wall end can
    // neither turn in place nor go forward without touching it.
    back_up_to_ = trail.PointBack(pose.position(), kWalkBackUpM);
    change_s_ = now_s + (back_up_to_ ? kWalkBackUpMaxS : kWalkBackUpBlindS);
    heading_rad_ = pose.theta;
    backing_up_ = true;
  }
  if (backing_up_ && now_s < change_s_) {
    if (!back_up_to_) return {-v_back, 0.0};
    // Reverse pure pursuit: the arc through the robot, tangent to its heading, that ends at the
    // trail point; driven backwards its curvature is 2 y / d^2 in the robot's frame.
    const Vec2 to = *back_up_to_ - pose.position();
    const double d2 = to.squaredNorm();
    if (d2 > kWalkBackUpReachedM * kWalkBackUpReachedM) {
      const double c = std::cos(pose.theta), s = std::sin(pose.theta);
      const double x = c * to.x() + s * to.y();
      const double y = -s * to.x() + c * to.y();
      const double w_max = 2.0 * geometry_.max_wheel_speed_mps / geometry_.wheel_base_m;
      const double omega = x < 0.0 ? std::clamp(-v_back * 2.0 * y / d2, -w_max, w_max) : 0.0;
      return {-v_back, omega};
    }
  }
  backing_up_ = false;
  if (now_s >= change_s_) {
    std::uniform_real_distribution<double> turn(-kPi, kPi);
    std::uniform_real_distribution<double> hold(kWalkMinHoldS, kWalkMaxHoldS);
    heading_rad_ = WrapAngle(pose.theta + turn(rng_));
    change_s_ = now_s + hold(rng_);
  }
  return SteerToHeading(pose, heading_rad_, geometry_);
}

}  // namespace pe::agent
