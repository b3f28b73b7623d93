// The agents' configurations follow the clock mode (launch::OverridesForMode), for episodes and
// for pe_run --write-configs alike.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/process.hpp"
#include "tools/launch/episode.hpp"

namespace pe::launch {
namespace {

using Overrides = std::map<std::string, std::string>;

TEST(LaunchModes, LockstepTurnsTheStopOnSilenceOffAndKeepsTheCycleBudget) {
  const Overrides o = OverridesForMode({}, "lockstep");
  EXPECT_EQ(o.at("watchdog.stop_on_silence"), "false");
  EXPECT_EQ(o.count("planner.budget"), 0u);
}

TEST(LaunchModes, RealTimePlansOnTheWallTimeBudget) {
  const Overrides o = OverridesForMode({}, "realtime");
  EXPECT_EQ(o.at("planner.budget"), "time");
  EXPECT_EQ(o.count("watchdog.stop_on_silence"), 0u);
}

TEST(LaunchModes, AnExplicitSettingWins) {
  const Overrides o = OverridesForMode({{"planner.budget", "cycles"}}, "realtime");
  EXPECT_EQ(o.at("planner.budget"), "cycles");
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LaunchModes, WriteConfigsForRealTimeSelectsTheTimeBudget) {
  const std::string scenario = test::SourcePath("maps/scenarios/arena_20pct.yaml");
  for (const char* mode : {"realtime", "lockstep"}) {
    const std::string dir = test::TempDir();
    const test::RunResult r =
        test::Run({test::BinPath("pe_run"), scenario, "--mode", mode, "--write-configs", dir},
                  std::chrono::seconds(30));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string yaml = Slurp(dir + "/agent_P1.yaml");
    const bool time = yaml.find("budget: time") != std::string::npos;
    EXPECT_EQ(time, std::string(mode) == "realtime") << mode << "\n" << yaml;
  }
}

}  // namespace
}  // namespace pe::launch
