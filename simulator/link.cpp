#include "simulator/link.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/agent_seed.hpp"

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

void Link::ExpectAgentSeeds(std::vector<std::string> robot_ids, std::uint64_t episode_seed) {
  robot_ids_ = std::move(robot_ids);
  episode_seed_ = episode_seed;
}

std::optional<std::string> Link::WrongSeed(int robot, const pe::motor_command_t& msg) const {
  const auto r = static_cast<std::size_t>(robot);
  if (!msg.has_seed || r >= robot_ids_.size()) return std::nullopt;
  const std::string& id = robot_ids_[r];
  const std::uint64_t expected = AgentSeed(episode_seed_, id);
  const auto got = static_cast<std::uint64_t>(msg.seed);
  if (got == expected) return std::nullopt;
  std::ostringstream why;
  why << "seed mismatch: the agent of robot " << id << " runs with seed " << got;
  // Seeds pe_run derives name their episode seed; a hand-written seed does not have a small one.
  const std::uint64_t written_for = EpisodeSeedOf(got, id);
  if (written_for < (std::uint64_t{1} << 32)) {
    why << " (its configuration was written for episode seed " << written_for << ")";
  }
  why << ", but this episode's seed " << episode_seed_ << " gives robot " << id << " the seed "
      << expected << "; write the agents' configurations for this seed (pe_run SCENARIO --seed "
      << episode_seed_ << " --write-configs DIR) or start pe_sim with the seed they were written "
      << "for";
  return why.str();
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
