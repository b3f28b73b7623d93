#include "simulator/link.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace pe::sim {

Link::Link(Bus& bus, std::int64_t nonce, const FaultOptions& faults, std::uint64_t seed)
    : bus_(bus), nonce_(nonce), faults_(faults), rng_(seed ^ 0x5eedf00dULL) {}

bool Link::Chance(double p) {
  if (p <= 0.0) return false;
  return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p;
}

void Link::SendFrame(int robot, const pe::sensor_frame_t& frame, bool resend) {
  if (faults_.crash_at_tick >= 0 && frame.tick >= faults_.crash_at_tick)
    ::kill(::getpid(), SIGKILL);
  ++counters_.frames_sent;
  if (resend) ++counters_.frames_resent;
  if (Chance(faults_.drop_frames_p)) return;  // "lost" on the way out
  bus_.PublishFrame(robot, frame);
  if (Chance(faults_.duplicate_frames_p)) bus_.PublishFrame(robot, frame);
}

std::optional<WheelCommand> Link::Accept(const pe::motor_command_t* msg) {
  if (msg == nullptr || msg->nonce != nonce_ || !std::isfinite(msg->left) ||
      !std::isfinite(msg->right)) {
    ++counters_.commands_rejected;
    return std::nullopt;
  }
  if (Chance(faults_.drop_commands_p)) return std::nullopt;
  WheelCommand cmd{msg->left, msg->right};
  if (std::abs(cmd.left) > 1.0 || std::abs(cmd.right) > 1.0) {
    ++counters_.commands_clamped;
    cmd.left = std::clamp(cmd.left, -1.0, 1.0);
    cmd.right = std::clamp(cmd.right, -1.0, 1.0);
  }
  return cmd;
}

}  // namespace pe::sim

namespace pe::sim {

void TickReporter::AfterStep(const Simulation& sim, Link& link) {
  sim.FillTruth(truth_);
  link.bus().PublishTruth(truth_);
  const std::int64_t second = sim.utime() / 1000000;
  if (second > last_second_ && !sim.state().over()) {
    last_second_ = second;
    sim.FillStatus(link.counters(), status_);
    if (status_.reason.empty()) status_.reason = note_;
    link.bus().PublishEpisode(status_);
  }
}

}  // namespace pe::sim
