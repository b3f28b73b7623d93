// The determinism guard (the speed issue): the named set of episodes gives exactly the digests of
// tests/integration/data/episode_digests.txt. pe_sim hashes every sensor frame it fills, every
// command it applies and every state it steps to (simulator/episode_digest.hpp), so a change made
// for speed that alters any episode in any value fails here. Only tools/rebaseline.sh rewrites
// the file, in a commit whose message starts "behaviour change:".

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/process.hpp"
#include "tools/launch/child_process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

struct Expected {
  std::string scenario;
  int seed = 0;
  std::string sensors, motor, truth;
};

std::vector<Expected> ReadDigests() {
  std::vector<Expected> out;
  for (const std::string& line :
       ReadLines(SourcePath("tests/integration/data/episode_digests.txt"))) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream in(line);
    Expected e;
    in >> e.scenario >> e.seed >> e.sensors >> e.motor >> e.truth;
    EXPECT_FALSE(in.fail()) << "bad line: " << line;
    out.push_back(e);
  }
  return out;
}

TEST(EpisodeDigests, TheNamedSetIsThePaperScenariosAtSeedsOneToFiveAndTheOpenMap) {
  std::vector<std::string> names;
  for (const Expected& e : ReadDigests())
    names.push_back(e.scenario + " " + std::to_string(e.seed));
  std::vector<std::string> want;
  for (const char* s : {"arena_0pct", "arena_10pct", "arena_20pct"}) {
    for (int seed = 1; seed <= 5; ++seed)
      want.push_back(std::string(s) + " " + std::to_string(seed));
  }
  want.push_back("open 1");
  EXPECT_EQ(names, want);
}

TEST(EpisodeDigests, EveryEpisodeOfTheNamedSetIsUnchanged) {
  for (const Expected& e : ReadDigests()) {
    const RunResult r =
        pe::test::Run({BinPath("pe_run"), SourcePath("maps/scenarios/" + e.scenario + ".yaml"),
                       "--seed", std::to_string(e.seed), "--lcm-url", UniqueLcmUrl()},
                      120s);
    ASSERT_EQ(r.exit_code, 0) << e.scenario << " seed " << e.seed << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(launch::LastLine(r.out));
    ASSERT_TRUE(j.contains("digest")) << r.out;
    const nlohmann::json& d = j["digest"];
    EXPECT_EQ(d["sensors"].get<std::string>(), e.sensors) << e.scenario << " seed " << e.seed;
    EXPECT_EQ(d["motor"].get<std::string>(), e.motor) << e.scenario << " seed " << e.seed;
    EXPECT_EQ(d["truth"].get<std::string>(), e.truth)
        << e.scenario << " seed " << e.seed
        << ": the episode changed. A change made for speed must leave it as it was; a behaviour "
           "change runs tools/rebaseline.sh and says so in its commit message";
  }
}

}  // namespace
}  // namespace pe::test
