#include "agent/reactive/obstacle_avoidance.hpp"

#include <cmath>

namespace pe::agent {
namespace {

bool Triggered(const RangeReading& r) { return r.distance_m > 0.0 && r.distance_m < r.max_m; }

// Below this forward speed a command is a turn in place [m/s].
constexpr double kSpinSpeedMps = 1e-6;

}  // namespace

double Algorithm2TurnDeg(double distance_m, double max_m) {
  if (!(distance_m > 0.0 && distance_m < max_m)) return 0.0;
  return max_m / distance_m * 2.0;
}

AvoidanceResult AvoidObstacles(const std::array<RangeReading, 3>& ranges,
                               const WheelSpeeds& desired, const DriveGeometry& geometry,
                               double tick_s) {
  const RangeReading& ctr = ranges[kRangeCentre];
  const RangeReading& left = ranges[kRangeLeft];
  const RangeReading& right = ranges[kRangeRight];
  Twist twist = WheelsToTwist(ClampKeepTurn(desired), geometry);

  AvoidanceResult out;
  // A turn in place is left alone: the sensors watch the way ahead of forward motion, and turning
  // the robot back against the path's own spin each tick is a livelock (the robot stood turning
  // to and fro for the whole stuck window, again and again).
  if (std::abs(twist.v_mps) < kSpinSpeedMps) {
    out.wheels = ClampKeepTurn(desired);
    return out;
  }
  out.centre_blocked = Triggered(ctr);
  const double turn_right = Algorithm2TurnDeg(right.distance_m, right.max_m);
  const double turn_left = Algorithm2TurnDeg(left.distance_m, left.max_m);

  double turn_deg = 0.0;
  if (turn_right > turn_left) {
    turn_deg = turn_right;  // right side closer: turn left
  } else if (turn_left > 0.0) {
    turn_deg = -turn_left;  // left side closer (or a tie): turn right
  } else if (out.centre_blocked) {
    const double free_left = left.max_m > 0.0 ? left.distance_m / left.max_m : 0.0;
    const double free_right = right.max_m > 0.0 ? right.distance_m / right.max_m : 0.0;
    double sign = 1.0;
    if (free_right > free_left || (free_right == free_left && twist.omega_rps < 0.0)) sign = -1.0;
    turn_deg = sign * Algorithm2TurnDeg(ctr.distance_m, ctr.max_m);
  }

  if (out.centre_blocked) twist.v_mps = std::min(twist.v_mps, 0.0);
  if (turn_deg != 0.0) twist.omega_rps = DegToRad(turn_deg) / tick_s;
  out.overridden = out.centre_blocked || turn_deg != 0.0;
  out.turn_deg = turn_deg;
  out.wheels = out.overridden ? TwistToWheels(twist, geometry) : ClampKeepTurn(desired);
  return out;
}

}  // namespace pe::agent
