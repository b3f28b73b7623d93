// The simulator's command path on fuzzed MOTOR payloads: decoded as pe_sim's LCM bridge does
// (DecodeUntrusted: an undecodable payload becomes null), then checked by simulator/link. Whatever
// comes in, an accepted command is finite and within [-1, 1], every rejection is counted, and
// only a command reporting another seed than its robot's fails the seed handshake.

#include <cmath>
#include <pe/motor_command_t.hpp>

#include "common/agent_seed.hpp"
#include "common/lcm_decode.hpp"
#include "simulator/link.hpp"
#include "tests/fuzz/fuzz_entry.hpp"

namespace pe::fuzz {
namespace {

class NullBus : public sim::Bus {
 public:
  void SetCommandHandler(CommandHandler) override {}
  void PublishFrame(int, const pe::sensor_frame_t&) override {}
  void PublishTruth(const pe::world_state_t&) override {}
  void PublishEpisode(const pe::episode_status_t&) override {}
  void PublishProvenance(const pe::provenance_t&) override {}
  bool Poll(std::chrono::microseconds) override { return true; }
};

}  // namespace

PE_FUZZ_TARGET(FuzzSimCommand) {
  constexpr std::int64_t kNonce = 4242;
  NullBus bus;
  sim::Link link(bus, kNonce, sim::FaultOptions{}, 1);
  link.ExpectAgentSeeds({"E1"}, 1);
  pe::motor_command_t msg;
  const bool decoded = DecodeUntrusted(msg, data, static_cast<int>(size)) >= 0;
  const auto before = link.counters().commands_rejected;
  const auto cmd = link.Accept(decoded ? &msg : nullptr);
  if (cmd) {
    PE_FUZZ_CHECK(decoded && msg.nonce == kNonce);
    PE_FUZZ_CHECK(std::isfinite(cmd->left) && std::abs(cmd->left) <= 1.0);
    PE_FUZZ_CHECK(std::isfinite(cmd->right) && std::abs(cmd->right) <= 1.0);
    // The seed handshake: only a reported seed other than robot E1's of episode seed 1 ends it.
    const bool wrong = link.WrongSeed(0, msg).has_value();
    PE_FUZZ_CHECK(wrong ==
                  (msg.has_seed && static_cast<std::uint64_t>(msg.seed) != AgentSeed(1, "E1")));
  } else {
    PE_FUZZ_CHECK(link.counters().commands_rejected == before + 1);
  }
  return 0;
}

}  // namespace pe::fuzz
