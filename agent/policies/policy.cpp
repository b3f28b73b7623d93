#include "agent/policies/policy.hpp"

#include <algorithm>
#include <cmath>

#include "common/input_error.hpp"

namespace pe::agent {
namespace {

// A straight leg that moved less than kMinProgressM over the last kProgressWindowS is blocked
// (Algorithm 2 stops forward motion within the centre sensor's 12 in of a wall).
constexpr double kProgressWindowS = 0.5;
constexpr double kMinProgressM = 2.0 * kMetresPerInch;
// A straight leg that Algorithm 2 has turned this far off its heading has met an obstacle.
constexpr double kDeflectRad = 15.0 * kPi / 180.0;
// The bounce looks for obstacles this far around the robot's centre (the apex is 12 in ahead of
// it, the centre sensor's range 12 in more) with this many rays.
constexpr double kBounceProbeM = 1.0;
constexpr int kBounceProbeRays = 72;
// Turning in place: done within kTurnDoneRad of the bounce heading; full wheel speed beyond
// kTurnFullRad of it, proportionally less inside (the command takes effect a frame later), at
// least kTurnMinWheel. A turn that has not finished in kMaxTurnS (rotation blocked) gives up and
// drives on, to bounce afresh.
constexpr double kTurnDoneRad = 0.1;
constexpr double kTurnFullRad = 0.5;
constexpr double kTurnMinWheel = 0.2;
constexpr double kMaxTurnS = 2.0;

}  // namespace

std::string PolicyName(Policy p) {
  switch (p) {
    case Policy::kParked:
      return "parked";
    case Policy::kLine:
      return "line";
    case Policy::kCircle:
      return "circle";
  }
  return "?";
}

Policy ParsePolicy(const std::string& name, const std::string& where) {
  if (name == "parked") return Policy::kParked;
  if (name == "line") return Policy::kLine;
  if (name == "circle") return Policy::kCircle;
  throw InputError(where + ": expected parked, line or circle, got '" + name + "'");
}

WheelSpeeds CircleWheels(double radius_m, double wheel_base_m) {
  const double half = wheel_base_m / 2.0;
  return {(radius_m - half) / (radius_m + half), 1.0};
}

std::optional<Vec2> ObstacleNormal(const OccupancyGrid& belief, const Vec2& position,
                                   double probe_m) {
  Vec2 towards = Vec2::Zero();  // weighted sum of directions to nearby obstacles
  for (int k = 0; k < kBounceProbeRays; ++k) {
    const double a = 2.0 * kPi * k / kBounceProbeRays;
    const Vec2 dir(std::cos(a), std::sin(a));
    const double d = CastRay(belief, position, dir, probe_m);
    if (d < probe_m) towards += (1.0 - d / probe_m) * dir;
  }
  if (towards.norm() < 1e-9) return std::nullopt;
  return -towards.normalized();
}

Vec2 Mirror(const Vec2& heading, const Vec2& normal) {
  return heading - 2.0 * heading.dot(normal) * normal;
}

PolicyBehaviour::PolicyBehaviour(Policy policy, double circle_radius_m, double wheel_base_m)
    : policy_(policy) {
  switch (policy) {
    case Policy::kParked:
      wheels_ = {0.0, 0.0};
      break;
    case Policy::kLine:
      wheels_ = {1.0, 1.0};
      break;
    case Policy::kCircle:
      wheels_ = CircleWheels(circle_radius_m, wheel_base_m);
      break;
  }
}

BehaviourDecision PolicyBehaviour::Decide(const BehaviourInput& in) {
  if (policy_ == Policy::kLine) return Line(in);
  BehaviourDecision d;
  d.mode = PolicyName(policy_);
  d.open_loop = wheels_;
  d.avoid_obstacles = policy_ != Policy::kParked;
  return d;
}

BehaviourDecision PolicyBehaviour::Line(const BehaviourInput& in) {
  BehaviourDecision d;
  d.mode = PolicyName(policy_);
  const Vec2 here = in.pose.position();
  const auto start_leg = [&] {
    leg_.clear();
    leg_.emplace_back(in.now_s, here);
    leg_heading_rad_ = in.pose.theta;
  };
  if (leg_.empty()) start_leg();
  if (!turn_to_rad_) {
    leg_.emplace_back(in.now_s, here);
    while (leg_.size() > 1 && in.now_s - leg_[1].first >= kProgressWindowS) leg_.pop_front();
    const bool blocked = in.now_s - leg_.front().first >= kProgressWindowS &&
                         (here - leg_.front().second).norm() < kMinProgressM;
    const bool deflected = std::abs(WrapAngle(in.pose.theta - leg_heading_rad_)) > kDeflectRad;
    if (blocked || deflected) {
      const Vec2 leg(std::cos(leg_heading_rad_), std::sin(leg_heading_rad_));
      const std::optional<Vec2> n = ObstacleNormal(in.belief, here, kBounceProbeM);
      if (n && leg.dot(*n) < 0.0) {
        const Vec2 out = Mirror(leg, *n);
        turn_to_rad_ = std::atan2(out.y(), out.x());
      } else if (blocked) {
        // Stopped by something the belief does not show in front: away from what it does show,
        // else (nothing shown, or already facing away from it) back.
        const double back = WrapAngle(in.pose.theta + kPi);
        const double away = n ? std::atan2(n->y(), n->x()) : back;
        turn_to_rad_ = std::abs(WrapAngle(away - in.pose.theta)) > kTurnDoneRad ? away : back;
      } else {
        start_leg();  // turned while already heading away from every obstacle: carry on
      }
      if (turn_to_rad_) {
        leg_.clear();
        leg_.emplace_back(in.now_s, here);  // the turn's start time
      }
    }
  }
  if (turn_to_rad_) {
    const double err = WrapAngle(*turn_to_rad_ - in.pose.theta);
    if (std::abs(err) > kTurnDoneRad && in.now_s - leg_.front().first < kMaxTurnS) {
      // Turning in place moves the apex sideways, which the range sensors' rules would fight.
      const double w = std::max(kTurnMinWheel, std::min(1.0, std::abs(err) / kTurnFullRad));
      d.open_loop = err > 0.0 ? WheelSpeeds{-w, w} : WheelSpeeds{w, -w};
      d.avoid_obstacles = false;
      return d;
    }
    turn_to_rad_.reset();
    start_leg();
  }
  d.open_loop = wheels_;
  d.avoid_obstacles = true;
  return d;
}

}  // namespace pe::agent
