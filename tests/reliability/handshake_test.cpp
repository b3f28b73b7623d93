// The seed handshake (lcmtypes/README.md): agents started by hand from configurations written for
// another episode seed make pe_sim end the episode at once, naming both seeds, instead of playing
// the configurations' episode under its own seed. A scripted policy reports no seed.

#include <gtest/gtest.h>
#include <signal.h>

#include <nlohmann/json.hpp>
#include <pe/world_state_t.hpp>

#include "tests/reliability/rel_support.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

// --monitor: a test reads TRUTH.
std::vector<std::string> SimArgv(const std::string& seed, const std::string& url) {
  return {
      BinPath("pe_sim"), ArenaScenario(), "--mode", "lockstep", "--seed", seed, "--lcm-url", url,
      "--quiet",         "--monitor"};
}

TEST(SeedHandshake, AnAgentConfiguredForAnotherSeedAbortsTheEpisodeNamingBothSeeds) {
  const AgentConfigs seed3 = WriteConfigs(ArenaScenario(), "3");
  const AgentConfigs seed5 = WriteConfigs(ArenaScenario(), "5");
  const std::string url = UniqueLcmUrl();
  Process pursuer(AgentArgv("pursuer", "P1", seed3.pursuer_yaml, url));
  Process evader(AgentArgv("evader", "E1", seed5.evader_yaml, url));
  Process sim(SimArgv("3", url));
  const auto code = sim.Wait(20s);
  ASSERT_TRUE(code.has_value()) << "pe_sim played on with an agent of another seed";
  EXPECT_EQ(*code, 3) << sim.Stderr();
  const nlohmann::json r = nlohmann::json::parse(sim.LastStdoutLine());
  EXPECT_EQ(r["outcome"], "aborted");
  const std::string reason = r["reason"].get<std::string>();
  EXPECT_NE(reason.find("robot E1"), std::string::npos) << reason;
  EXPECT_EQ(reason.find("robot P1"), std::string::npos) << "P1's seed is right: " << reason;
  EXPECT_NE(reason.find("written for episode seed 5"), std::string::npos) << reason;
  EXPECT_NE(reason.find("this episode's seed 3"), std::string::npos) << reason;
  EXPECT_LE(r["ticks"].get<long>(), 1) << "ended in the start-up handshake";
  EXPECT_NE(sim.Stderr().find(reason), std::string::npos) << sim.Stderr();
}

TEST(SeedHandshake, TheRightSeedsAndAScriptedPolicyOfAnySeedRun) {
  const AgentConfigs seed3 = WriteConfigs(ArenaScenario(), "3");
  const AgentConfigs seed5 = WriteConfigs(ArenaScenario(), "5");
  const std::string url = UniqueLcmUrl();
  RawListener truth(url, "TRUTH");
  ASSERT_TRUE(truth.good());
  Process pursuer(AgentArgv("pursuer", "P1", seed3.pursuer_yaml, url));
  // A scripted policy draws no random numbers: its configuration's seed does not matter.
  std::vector<std::string> evader_argv = AgentArgv("evader", "E1", seed5.evader_yaml, url);
  evader_argv.insert(evader_argv.end(), {"--policy", "line"});
  Process evader(evader_argv);
  Process sim(SimArgv("3", url));
  const auto last_tick = [&] {
    const auto states = truth.Decoded<pe::world_state_t>("TRUTH");
    return states.empty() ? std::int64_t{-1} : states.back().tick;
  };
  EXPECT_TRUE(WaitUntil([&] { return last_tick() >= 20 || !sim.Running(); }, 20s));
  ASSERT_TRUE(sim.Running()) << sim.LastStdoutLine() << sim.Stderr();
  EXPECT_GE(last_tick(), 20);
  sim.Signal(SIGTERM);
  ASSERT_TRUE(sim.Wait(5s).has_value());
  const nlohmann::json r = nlohmann::json::parse(sim.LastStdoutLine());
  EXPECT_EQ(r["reason"], "interrupted") << r.dump();
}

}  // namespace
}  // namespace pe::test
