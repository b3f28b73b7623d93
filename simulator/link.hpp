#pragma once
// The simulator's side of the frame/command exchange, shared by both clocks: sends frames with
// the test fault options (drop, duplicate), and validates received commands (nonce, NaN/inf,
// range) with counters.

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "simulator/bus.hpp"
#include "simulator/kinematics.hpp"
#include "simulator/simulation.hpp"

namespace pe::sim {

// Test options (pe_sim --test-*): probabilities in [0, 1], seeded from the episode seed.
struct FaultOptions {
  double drop_frames_p = 0.0;
  double drop_commands_p = 0.0;
  double duplicate_frames_p = 0.0;
  // The simulator kills itself (SIGKILL: no result line, no clean-up) on sending this tick's
  // first frame; -1 never. For tests of whoever runs pe_sim.
  std::int64_t crash_at_tick = -1;
};

class Link {
 public:
  Link(Bus& bus, std::int64_t nonce, const FaultOptions& faults, std::uint64_t seed);

  // Publishes a frame (maybe dropped or duplicated by the test options); counts it.
  void SendFrame(int robot, const pe::sensor_frame_t& frame, bool resend);
  // Validates a command: null (undecodable), another nonce, NaN or inf → rejected (nullopt,
  // counted); a command dropped by --test-drop-commands → nullopt, not counted as rejected;
  // finite out-of-range speeds are clamped to [-1, 1] and counted.
  std::optional<WheelCommand> Accept(const pe::motor_command_t* msg);
  // The seed handshake (lcmtypes/README.md): from now on, a command that reports a seed other
  // than AgentSeed(episode_seed, its robot's id) is refused by WrongSeed. Without this call (the
  // clocks' own tests, pe_log check's replay) no seed is checked.
  void ExpectAgentSeeds(std::vector<std::string> robot_ids, std::uint64_t episode_seed);
  // Why an accepted command of `robot` must end the episode: its agent runs with another seed
  // than this episode's (configurations written for another --seed); nullopt when it is fine.
  std::optional<std::string> WrongSeed(int robot, const pe::motor_command_t& msg) const;
  // A command that was valid but for the wrong tick.
  void Reject() { ++counters_.commands_rejected; }
  void CountAccepted() { ++counters_.commands_received; }

  Bus& bus() { return bus_; }
  const LinkCounters& counters() const { return counters_; }

 private:
  bool Chance(double p);

  Bus& bus_;
  const std::int64_t nonce_;
  const FaultOptions faults_;
  std::mt19937_64 rng_;
  LinkCounters counters_;
  std::vector<std::string> robot_ids_;  // empty: seeds are not checked
  std::uint64_t episode_seed_ = 0;
};

}  // namespace pe::sim

namespace pe::sim {

// After a step: TRUTH every tick, EPISODE when a whole simulated second has passed. Scratch
// messages are reused to keep the tick allocation-free.
class TickReporter {
 public:
  void AfterStep(const Simulation& sim, Link& link);
  // Shown as EPISODE's reason while the episode runs (a dead agent); "" for none.
  void set_note(std::string note) { note_ = std::move(note); }

 private:
  std::string note_;
  pe::world_state_t truth_;
  pe::episode_status_t status_;
  std::int64_t last_second_ = 0;
};

}  // namespace pe::sim
