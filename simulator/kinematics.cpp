#include "simulator/kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace pe::sim {
namespace {
double Clamp1(double v) { return std::isnan(v) ? 0.0 : std::clamp(v, -1.0, 1.0); }
}  // namespace

WheelSpeeds Saturate(const WheelCommand& cmd, double max_wheel_speed_mps) {
  return {Clamp1(cmd.left) * max_wheel_speed_mps, Clamp1(cmd.right) * max_wheel_speed_mps};
}

Pose2 IntegrateDiffDrive(const Pose2& pose, const WheelSpeeds& wheels, double wheel_base_m,
                         double dt_s) {
  const double v = 0.5 * (wheels.left_mps + wheels.right_mps);
  const double omega = (wheels.right_mps - wheels.left_mps) / wheel_base_m;
  const double dtheta = omega * dt_s;
  Pose2 out = pose;
  if (std::abs(dtheta) < 1e-12) {
    out.x += v * dt_s * std::cos(pose.theta);
    out.y += v * dt_s * std::sin(pose.theta);
  } else {
    const double r = v / omega;
    out.x += r * (std::sin(pose.theta + dtheta) - std::sin(pose.theta));
    out.y -= r * (std::cos(pose.theta + dtheta) - std::cos(pose.theta));
  }
  out.theta = WrapAngle(pose.theta + dtheta);
  return out;
}

}  // namespace pe::sim
