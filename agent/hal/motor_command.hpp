#pragma once
// Hardware-abstraction boundary, output side: wheel speeds normalised to [-1, 1] of the robot's
// maximum wheel speed, answering one sensor frame. Mirrors pe::motor_command_t.

#include <cstdint>
#include <string>

namespace pe::agent {

struct WheelSpeeds {
  double left = 0.0;   // [-1, 1]
  double right = 0.0;  // [-1, 1]
  bool operator==(const WheelSpeeds&) const = default;
};

struct MotorCommand {
  std::int64_t nonce = 0;
  std::int64_t utime_us = 0;  // utime of the frame answered
  std::int64_t tick = 0;      // tick of the frame answered
  std::string robot_id;
  WheelSpeeds wheels;
  bool operator==(const MotorCommand&) const = default;
};

}  // namespace pe::agent
