#include "agent/diff_drive.hpp"

#include <algorithm>
#include <cmath>

namespace pe::agent {

WheelSpeeds ClampKeepTurn(WheelSpeeds w) {
  if (!std::isfinite(w.left)) w.left = 0.0;
  if (!std::isfinite(w.right)) w.right = 0.0;
  if (std::abs(w.left) <= 1.0 && std::abs(w.right) <= 1.0) return w;  // exact when in range
  const double diff = std::clamp(w.right - w.left, -2.0, 2.0);
  const double room = 1.0 - std::abs(diff) / 2.0;
  const double mean = std::clamp((w.left + w.right) / 2.0, -room, room);
  return {std::clamp(mean - diff / 2.0, -1.0, 1.0), std::clamp(mean + diff / 2.0, -1.0, 1.0)};
}

WheelSpeeds TwistToWheels(const Twist& t, const DriveGeometry& g) {
  const double half = t.omega_rps * g.wheel_base_m / 2.0;
  return ClampKeepTurn(
      {(t.v_mps - half) / g.max_wheel_speed_mps, (t.v_mps + half) / g.max_wheel_speed_mps});
}

Twist WheelsToTwist(const WheelSpeeds& w, const DriveGeometry& g) {
  return {(w.left + w.right) / 2.0 * g.max_wheel_speed_mps,
          (w.right - w.left) * g.max_wheel_speed_mps / g.wheel_base_m};
}

}  // namespace pe::agent
