#pragma once
// The agent's watchdog, as logic fed with monotonic seconds by the driver (the hardware boundary
// may read the monotonic clock; behaviour never does). Frames stop for frame_timeout_s: stop the
// motors (repeated every frame_timeout_s while silent, in case a stop is lost); frames return:
// resume. Silence for exit_after_silence_s after a frame, or no first frame within
// startup_timeout_s: exit.

#include <string>

#include "agent/config.hpp"

namespace pe::agent {

enum class WatchdogAction { kNone, kStopMotors, kExit };

class Watchdog {
 public:
  Watchdog(const WatchdogConfig& config, double start_s);

  // A valid frame of this episode arrived. Returns true when it ends a silence (motors resume).
  bool OnFrame(double now_s);
  WatchdogAction Poll(double now_s);

  bool silent() const { return silent_; }
  bool had_frame() const { return had_frame_; }
  // Why Poll() said kExit.
  std::string ExitReason() const;

 private:
  WatchdogConfig config_;
  double last_frame_s_;
  double last_stop_s_ = 0.0;
  bool had_frame_ = false;
  bool silent_ = false;
};

}  // namespace pe::agent
