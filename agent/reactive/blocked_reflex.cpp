#include "agent/reactive/blocked_reflex.hpp"

#include <cmath>

namespace pe::agent {
namespace {

// Commanded but not moving for this many ticks: blocked.
constexpr int kStillTicks = 3;
// Moved less than this since the last tick: not moving [m], [rad].
constexpr double kStillM = 0.002;
constexpr double kStillRad = 0.005;
// Each escape motion runs this long at most, at this share of full wheel speed.
constexpr double kPrimitiveS = 0.5;
constexpr double kEscapeSpeed = 0.6;
// An escape that moved the robot this far (or turned it this much) got it clear.
constexpr double kClearM = 2.0 * kMetresPerInch;
constexpr double kClearRad = 0.3;

bool Moving(const WheelSpeeds& w) { return std::abs(w.left) + std::abs(w.right) > 0.05; }

}  // namespace

WheelSpeeds BlockedReflex::Primitive(int k) const {
  const double s = kEscapeSpeed;
  // The opposite of the refused motion first; then straight back, straight on, and both spins.
  const WheelSpeeds opposite{-blocked_.left, -blocked_.right};
  const WheelSpeeds all[kPrimitives] = {opposite, {-s, -s}, {s, s}, {-s, s}, {s, -s}};
  return all[k];
}

WheelSpeeds BlockedReflex::Step(double now_s, const Pose2& pose, const WheelSpeeds& wanted) {
  const bool moved = have_last_ && ((pose.position() - last_pose_.position()).norm() > kStillM ||
                                    std::abs(WrapAngle(pose.theta - last_pose_.theta)) > kStillRad);
  if (active_) {
    const bool clear = (pose.position() - primitive_start_.position()).norm() > kClearM ||
                       std::abs(WrapAngle(pose.theta - primitive_start_.theta)) > kClearRad;
    if (clear) {
      active_ = false;
      still_ticks_ = 0;
    } else if (now_s >= primitive_until_s_ || (!moved && ++still_ticks_ >= kStillTicks)) {
      // This one does not get it out (or not fast enough): the next.
      primitive_ = (primitive_ + 1) % kPrimitives;
      primitive_until_s_ = now_s + kPrimitiveS;
      primitive_start_ = pose;
      still_ticks_ = 0;
    } else if (moved) {
      still_ticks_ = 0;
    }
  } else if (have_last_ && Moving(last_sent_) && !moved) {
    if (++still_ticks_ >= kStillTicks) {
      active_ = true;
      blocked_ = last_sent_;
      primitive_ = 0;
      primitive_until_s_ = now_s + kPrimitiveS;
      primitive_start_ = pose;
      still_ticks_ = 0;
    }
  } else {
    still_ticks_ = 0;
  }
  const WheelSpeeds out = active_ ? Primitive(primitive_) : wanted;
  have_last_ = true;
  last_pose_ = pose;
  last_sent_ = out;
  return out;
}

}  // namespace pe::agent
