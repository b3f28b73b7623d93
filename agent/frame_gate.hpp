#pragma once
// Frame acceptance, kept apart from LCM so it can be tested: validates a frame, latches the
// episode nonce of the first valid frame, and applies the lockstep rule on ticks.

#include <cstdint>
#include <string>

#include "agent/hal/sensor_frame.hpp"
#include "agent/state.hpp"

namespace pe::agent {

enum class FrameVerdict {
  kAccept,     // a new tick: run the tasks and answer
  kResend,     // the tick last answered: answer again with the cached command, run nothing
  kStale,      // older than the tick last answered: ignore
  kForeign,    // another episode's nonce: ignore
  kMalformed,  // fails validation: ignore
};

const char* VerdictName(FrameVerdict v);

// What a plausible frame can hold, from what the robot knows before it starts. Finite but absurd
// values (a pose a kilometre outside the world, a ray longer than the scanner reaches) would make
// mapping walk rays for ever, so they are rejected like NaN.
struct FrameLimits {
  double min_x_m = -1e300, max_x_m = 1e300, min_y_m = -1e300, max_y_m = 1e300;
  double max_ray_m = 1e300;  // vision and range-sensor distances
  // |ray angle| from the heading: half the scanner's field of view (the configured
  // sensors.vision_fov_deg), with a little slack for the float angles.
  double max_ray_angle_rad = 1e300;
  // > 0: a frame's utime is its tick at this rate (the configured timing.tick_hz), within half a
  // period; a frame from a simulator at another rate is refused, since every task rate assumes it.
  double tick_hz = 0.0;
};

// The world's bounds with a margin of one metre, and the vision range (a range sensor never
// reaches further than the longer of it and its own maximum).
FrameLimits LimitsFor(double origin_x_m, double origin_y_m, double width_m, double height_m,
                      double vision_range_m, double vision_fov_deg = 360.0, double tick_hz = 0.0);

// Empty when the frame is well formed for this robot, else the reason: wrong robot id,
// non-finite or negative values, a pose outside the limits, a distance beyond the limits, a ray
// count other than `expected_rays`, a robot hit without a valid robot index, an unknown hit kind.
std::string ValidateFrame(const SensorFrame& frame, const std::string& robot_id, int expected_rays,
                          const FrameLimits& limits = {});

class FrameGate {
 public:
  FrameGate(std::string robot_id, int expected_rays, FrameLimits limits = {});

  // Classifies and counts the frame; an accepted frame becomes the last answered tick (and
  // latches the nonce if it is the first). `why` receives the reason of a rejection.
  FrameVerdict Admit(const SensorFrame& frame, std::string* why = nullptr);
  // What Admit would say now, without counting or latching anything.
  FrameVerdict Classify(const SensorFrame& frame) const;
  // A payload that could not even be decoded.
  void CountUndecodable() { ++counters_.rejected; }
  void CountSuperseded() { ++counters_.superseded; }

  const FrameCounters& counters() const { return counters_; }
  bool latched() const { return latched_; }
  std::int64_t nonce() const { return nonce_; }
  std::int64_t last_tick() const { return last_tick_; }

 private:
  std::string robot_id_;
  int expected_rays_;
  FrameLimits limits_;
  bool latched_ = false;
  std::int64_t nonce_ = 0;
  std::int64_t last_tick_ = -1;
  FrameCounters counters_;
};

}  // namespace pe::agent
