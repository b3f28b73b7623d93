#pragma once
// Hardware-abstraction boundary, input side: everything one robot senses at one tick, as plain
// data (no LCM). Mirrors pe::sensor_frame_t; a real robot's driver would fill the same struct.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/geometry.hpp"

namespace pe::agent {

enum class RayHit : std::int8_t { kNothing = 0, kObstacle = 1, kRobot = 2 };
enum class RobotClass : std::int8_t { kNone = 0, kPursuer = 1, kEvader = 2 };

// One range sensor reading; sensors sit at the apex.
struct RangeReading {
  double angle_rad = 0.0;   // mounting angle relative to the heading
  double distance_m = 0.0;  // equals max_m when nothing is seen
  double max_m = 0.0;
};

// Indices into SensorFrame::ranges.
constexpr int kRangeCentre = 0;
constexpr int kRangeLeft = 1;
constexpr int kRangeRight = 2;

struct VisionRay {
  double angle_rad = 0.0;   // relative to the heading
  double distance_m = 0.0;  // the scanner's range when nothing was hit
  RayHit hit = RayHit::kNothing;
  RobotClass robot_class = RobotClass::kNone;
  int robot_index = -1;  // index into SensorFrame::robot_ids when hit == kRobot, else -1
};

struct SensorFrame {
  std::int64_t nonce = 0;
  std::int64_t utime_us = 0;  // the agent's only clock
  std::int64_t tick = 0;      // a resent frame repeats its tick
  std::string robot_id;
  Pose2 pose;  // odometry, world frame, centroid
  std::array<RangeReading, 3> ranges{};
  std::vector<VisionRay> rays;  // rays start at the centroid
  std::vector<std::string> robot_ids;
  double vision_range_m = 0.0;

  double now_s() const { return static_cast<double>(utime_us) * 1e-6; }
};

}  // namespace pe::agent
