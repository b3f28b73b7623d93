#pragma once
// Each agent's seed, derived from the episode seed and the robot's id, so that agents never share
// a random stream and an episode is reproducible from its seed alone. pe_run writes it into the
// agent configurations; pe_sim checks the seed each agent reports against it (the start-up
// handshake, lcmtypes/README.md).

#include <cstdint>
#include <string>

namespace pe {

std::uint64_t AgentSeed(std::uint64_t episode_seed, const std::string& robot_id);

// The episode seed for which AgentSeed(episode seed, robot_id) is `agent_seed` (the derivation is
// a bijection), so that a mismatch can name the episode a configuration was written for.
std::uint64_t EpisodeSeedOf(std::uint64_t agent_seed, const std::string& robot_id);

}  // namespace pe
