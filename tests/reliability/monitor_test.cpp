// The monitor channels (TRUTH, TELEMETRY_<ID>, BELIEF_<ID>) are published only when asked: a
// plain episode has no reader of them, and every process on the group would receive them. Without
// --monitor a pe_run episode puts only EPISODE (and PROVENANCE) beside the frames and commands on
// the bus; with --monitor, or --log, all of them; the episode is the same either way.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/reliability/rel_support.hpp"
#include "tools/launch/child_process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

struct Heard {
  std::size_t episode = 0, truth = 0, telemetry = 0, belief = 0;
  nlohmann::json summary;  // pe_run's line
  std::string Describe() const {
    return "heard EPISODE " + std::to_string(episode) + ", TRUTH " + std::to_string(truth) +
           ", TELEMETRY " + std::to_string(telemetry) + ", BELIEF " + std::to_string(belief) +
           "; pe_run: " + summary.dump();
  }
};

// One 3 s lockstep episode on the open map, heard by a listener on its URL.
Heard PlayEpisode(const std::vector<std::string>& extra) {
  const std::string url = UniqueLcmUrl();
  // A deep socket buffer, as pe_log record's: a lockstep episode's burst of frames would otherwise
  // overflow the kernel's default while a loaded machine keeps the listener from running.
  RawListener bus(url + "&recv_buf_size=4194304", "EPISODE|TRUTH|TELEMETRY_.*|BELIEF_.*");
  EXPECT_TRUE(bus.good());
  std::vector<std::string> argv = {BinPath("pe_run"), ShortOpenScenario(3.0), "--lcm-url", url};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const RunResult r = Run(argv, 120s);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // The final EPISODE goes out three times before pe_sim exits; let the listener catch up.
  WaitUntil([&] { return bus.Count("EPISODE") >= 3; }, 2s);
  Heard h;
  h.episode = bus.Count("EPISODE");
  h.truth = bus.Count("TRUTH");
  for (const char* id : {"P1", "E1"}) {
    h.telemetry += bus.Count(std::string("TELEMETRY_") + id);
    h.belief += bus.Count(std::string("BELIEF_") + id);
  }
  h.summary = nlohmann::json::parse(launch::LastLine(r.out), nullptr, false);
  return h;
}

TEST(MonitorChannels, APlainEpisodePublishesEpisodeButNoTruthTelemetryOrBelief) {
  const Heard h = PlayEpisode({});
  EXPECT_GE(h.episode, 3u) << h.Describe();
  EXPECT_EQ(h.truth, 0u) << h.Describe();
  EXPECT_EQ(h.telemetry, 0u) << h.Describe();
  EXPECT_EQ(h.belief, 0u) << h.Describe();
}

TEST(MonitorChannels, MonitorPublishesThemAllAndTheEpisodeIsTheSame) {
  const Heard off = PlayEpisode({"--seed", "2"});
  const Heard on = PlayEpisode({"--seed", "2", "--monitor"});
  EXPECT_GE(on.episode, 3u) << on.Describe();
  // 60 ticks: TRUTH every tick, telemetry at 5 Hz and beliefs at 1 Hz of each agent (UDP on a
  // loaded machine may lose a few).
  EXPECT_GE(on.truth, 30u) << on.Describe();
  EXPECT_GE(on.telemetry, 6u) << on.Describe();
  EXPECT_GE(on.belief, 2u) << on.Describe();
  ASSERT_TRUE(off.summary.contains("digest") && on.summary.contains("digest"))
      << off.Describe() << "\n"
      << on.Describe();
  EXPECT_EQ(off.summary["digest"], on.summary["digest"]) << off.Describe() << "\n" << on.Describe();
}

TEST(MonitorChannels, ALogTurnsTheMonitorOn) {
  const Heard h = PlayEpisode({"--log", TempDir() + "/episode.lcmlog"});
  EXPECT_GE(h.truth, 30u) << h.Describe();
  EXPECT_GE(h.telemetry, 6u) << h.Describe();
  EXPECT_GE(h.belief, 2u) << h.Describe();
}

}  // namespace
}  // namespace pe::test
