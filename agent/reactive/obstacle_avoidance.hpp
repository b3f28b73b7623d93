#pragma once
// The paper's Algorithm 2 (reactive obstacle avoidance with three range sensors at the apex), as
// a pure function that overrides a desired wheel command near obstacles:
//  - centre: d_ctr < R_ctr (and d_ctr > 0) stops forward motion (reversing stays allowed);
//  - sides: turnRight = (R_right / d_right) * 2 deg, turnLeft = (R_left / d_left) * 2 deg, each
//    only when d < R (docs/DESIGN.md section 10). If turnRight > turnLeft the robot turns left
//    (away from the right obstacle: the paper's "increase right motor speed") by turnRight degrees
//    this tick, else right by turnLeft; this turn replaces the desired one.
//  - Our addition: centre blocked with both sides clear would leave the paper's robot standing
//    forever, so it turns towards the freer side (larger d/R; a tie keeps the desired turn's
//    direction, else left) by (R_ctr / d_ctr) * 2 degrees.
// Readings d <= 0 (no valid echo) trigger nothing, as the paper's d_ctr > 0.
// A turn in place (no forward or backward speed) is not overridden: the rules guard forward
// motion, and turning a spinning robot back each tick livelocks it (the body guard keeps the
// turning body off known obstacles).

#include <array>

#include "agent/diff_drive.hpp"
#include "agent/hal/motor_command.hpp"
#include "agent/hal/sensor_frame.hpp"

namespace pe::agent {

struct AvoidanceResult {
  WheelSpeeds wheels;
  bool overridden = false;      // any rule fired
  bool centre_blocked = false;  // forward motion was stopped
  double turn_deg = 0.0;        // the turn imposed this tick, counter-clockwise positive
};

// ranges indexed kRangeCentre, kRangeLeft, kRangeRight; tick_s is the period over which the
// per-tick turn is spread (the motor-control period).
AvoidanceResult AvoidObstacles(const std::array<RangeReading, 3>& ranges,
                               const WheelSpeeds& desired, const DriveGeometry& geometry,
                               double tick_s);

// (R / d) * 2 degrees when 0 < d < R, else 0.
double Algorithm2TurnDeg(double distance_m, double max_m);

}  // namespace pe::agent
