#include "common/agent_seed.hpp"

#include <gtest/gtest.h>

namespace pe {
namespace {

// The seeds `pe_run maps/scenarios/arena_20pct.yaml --seed 3 --write-configs` wrote before the
// derivation moved here: a changed derivation would change every episode.
TEST(AgentSeed, IsTheDerivationThatEpisodesWereRecordedWith) {
  EXPECT_EQ(AgentSeed(3, "P1"), 17704478945395144563ULL);
  EXPECT_EQ(AgentSeed(3, "E1"), 17621148093004891399ULL);
}

// pe_sim names the episode seed a mismatched configuration was written for.
TEST(AgentSeed, EpisodeSeedOfInvertsTheDerivationForEveryRobot) {
  for (const std::uint64_t episode : {0ULL, 1ULL, 3ULL, 12345ULL, 0xffffffffffffffffULL}) {
    for (const char* id : {"P1", "E1", "E2", ""}) {
      EXPECT_EQ(EpisodeSeedOf(AgentSeed(episode, id), id), episode) << id << " " << episode;
    }
  }
  EXPECT_NE(EpisodeSeedOf(AgentSeed(3, "P1"), "E1"), 3u) << "the id is part of the derivation";
}

}  // namespace
}  // namespace pe
