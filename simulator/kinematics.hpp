#pragma once
// Differential-drive kinematics of a triangle robot whose centroid is its turning centre.

#include "common/geometry.hpp"

namespace pe::sim {

// Wheel speed commands normalised to [-1, 1] of the robot's maximum wheel speed.
struct WheelCommand {
  double left = 0.0;
  double right = 0.0;
};

// Wheel speeds [m/s] from a normalised command, each clamped to [-1, 1] x max (NaN counts as 0;
// the LCM side rejects NaN before it gets here).
struct WheelSpeeds {
  double left_mps = 0.0;
  double right_mps = 0.0;
};
WheelSpeeds Saturate(const WheelCommand& cmd, double max_wheel_speed_mps);

// Exact integration over dt of constant wheel speeds: a straight line or a circular arc.
Pose2 IntegrateDiffDrive(const Pose2& pose, const WheelSpeeds& wheels, double wheel_base_m,
                         double dt_s);

}  // namespace pe::sim
