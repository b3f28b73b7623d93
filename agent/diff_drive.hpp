#pragma once
// Differential drive with the wheels at the rear corners (wheel base = the triangle's base):
// conversions between body twist and normalised wheel speeds.

#include "agent/hal/motor_command.hpp"

namespace pe::agent {

struct Twist {
  double v_mps = 0.0;      // forward speed of the turning centre
  double omega_rps = 0.0;  // counter-clockwise turn rate
};

struct DriveGeometry {
  double wheel_base_m = 0.3048;
  double max_wheel_speed_mps = 0.762;
};

// Saturates to [-1, 1] keeping the turn rate (the wheel difference) and giving up forward speed
// first; a difference beyond 2 becomes a spin in place. NaN becomes 0.
WheelSpeeds ClampKeepTurn(WheelSpeeds w);

WheelSpeeds TwistToWheels(const Twist& twist, const DriveGeometry& g);
Twist WheelsToTwist(const WheelSpeeds& w, const DriveGeometry& g);

}  // namespace pe::agent
