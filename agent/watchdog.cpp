#include "agent/watchdog.hpp"

#include <sstream>

namespace pe::agent {

Watchdog::Watchdog(const WatchdogConfig& config, double start_s)
    : config_(config), last_frame_s_(start_s) {}

bool Watchdog::OnFrame(double now_s) {
  const bool resumed = silent_;
  had_frame_ = true;
  silent_ = false;
  last_frame_s_ = now_s;
  return resumed;
}

WatchdogAction Watchdog::Poll(double now_s) {
  const double quiet_s = now_s - last_frame_s_;
  const double limit_s = had_frame_ ? config_.exit_after_silence_s : config_.startup_timeout_s;
  if (quiet_s >= limit_s) return WatchdogAction::kExit;
  if (!had_frame_) return WatchdogAction::kNone;  // motors never ran
  if (quiet_s < config_.frame_timeout_s) return WatchdogAction::kNone;
  if (!silent_ || now_s - last_stop_s_ >= config_.frame_timeout_s) {
    silent_ = true;
    last_stop_s_ = now_s;
    return WatchdogAction::kStopMotors;
  }
  return WatchdogAction::kNone;
}

std::string Watchdog::ExitReason() const {
  std::ostringstream s;
  if (had_frame_) {
    s << "no sensor frames for " << config_.exit_after_silence_s << " s (exit_after_silence_s)";
  } else {
    s << "no sensor frame within " << config_.startup_timeout_s
      << " s of start (startup_timeout_s)";
  }
  return s.str();
}

}  // namespace pe::agent
