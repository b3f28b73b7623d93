#pragma once
// A valid sensor frame for robot E1 of the arena configuration (tests/fuzz/agent_E1.yaml): the
// first frame of the agent fuzzer, and the seed of its corpus.

#include <cmath>
#include <pe/sensor_frame_t.hpp>

namespace pe::fuzz {

constexpr std::int64_t kFuzzNonce = 99;

inline pe::sensor_frame_t ValidFrame(std::int64_t tick, std::int64_t nonce) {
  constexpr double kIn = 0.0254;
  pe::sensor_frame_t f;
  f.nonce = nonce;
  f.utime = tick * 50000;
  f.tick = tick;
  f.robot_id = "E1";
  f.x = 540 * kIn;
  f.y = (60 + static_cast<double>(tick)) * kIn;
  f.theta = 2.0;
  const double angles[3] = {0.0, M_PI / 4, -M_PI / 4}, max_m[3] = {12 * kIn, 18 * kIn, 18 * kIn};
  for (int i = 0; i < 3; ++i) {
    f.range_angle[i] = angles[i];
    f.range_max[i] = max_m[i];
    f.range_distance[i] = max_m[i];
  }
  f.num_rays = 180;
  for (int i = 0; i < 180; ++i) {
    f.ray_angle.push_back(static_cast<float>(-M_PI + i * 2 * M_PI / 180));
    f.ray_distance.push_back(static_cast<float>(240 * kIn));
    f.ray_hit.push_back(i == 90 ? 2 : 0);  // one ray sees the pursuer
    f.ray_class.push_back(i == 90 ? 1 : 0);
    f.ray_robot.push_back(i == 90 ? 0 : -1);
  }
  f.num_robot_ids = 2;
  f.robot_ids = {"P1", "E1"};
  f.vision_range = 240 * kIn;
  return f;
}

}  // namespace pe::fuzz
