#include "agent/reactive/body_guard.hpp"

#include <cmath>

namespace pe::agent {

WheelSpeeds GuardBody(const OccupancyGrid& belief, const Pose2& pose,
                      const TriangleShape& footprint, const DriveGeometry& geometry,
                      double period_s, const WheelSpeeds& wheels) {
  if (belief.cells().empty()) return wheels;
  const auto hits = [&](const Twist& t) {
    // One period ahead, straight-line approximation of the arc (a few cm at most).
    const Pose2 next{pose.x + t.v_mps * std::cos(pose.theta) * period_s,
                     pose.y + t.v_mps * std::sin(pose.theta) * period_s,
                     pose.theta + t.omega_rps * period_s};
    return TriangleHitsOccupied(belief, TriangleVertices(next, footprint));
  };
  const Twist t = WheelsToTwist(wheels, geometry);
  if (!hits(t) || TriangleHitsOccupied(belief, TriangleVertices(pose, footprint))) return wheels;
  // The sweep would put a corner of the body (which the front range sensors do not watch) into a
  // known obstacle, and the whole move would be refused: keep the part that is free. A part that
  // does not move (the straight part of a turn in place) is no way out: taken, it froze the
  // robot for good, walk included.
  constexpr double kStillMps = 1e-6, kStillRps = 1e-6;
  if (const Twist straight{t.v_mps, 0.0}; std::abs(t.v_mps) > kStillMps && !hits(straight)) {
    return TwistToWheels(straight, geometry);
  }
  if (const Twist spin{0.0, t.omega_rps}; std::abs(t.omega_rps) > kStillRps && !hits(spin)) {
    return TwistToWheels(spin, geometry);
  }
  // Neither part is free: back straight off, the way the apex came (at half speed).
  if (const Twist back{-0.5 * geometry.max_wheel_speed_mps, 0.0}; !hits(back)) {
    return TwistToWheels(back, geometry);
  }
  return wheels;
}

}  // namespace pe::agent
