// Integration: real pe_sim and pe_agent processes over LCM, each test on its own URL.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "tests/integration/truth_recorder.hpp"
#include "tests/support/process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

const std::string kArena = SourcePath("maps/scenarios/arena_0pct.yaml");
constexpr double kRobotLengthM = 18.0 * 0.0254;

struct Episode {
  nlohmann::json summary;
  std::vector<TruthTick> truth;  // as heard on the bus (UDP: a loaded machine may drop some)
  std::string truth_csv;         // pe_sim's own record of every tick (lossless)
  std::string err;
};

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Episode RunPeRun(const std::vector<std::string>& extra) {
  const std::string url = UniqueLcmUrl();
  TruthRecorder recorder(url);
  EXPECT_TRUE(recorder.good());
  const std::string work = TempDir() + "/episode";
  std::vector<std::string> argv = {BinPath("pe_run"), kArena,       "--lcm-url", url,
                                   "--record",        "--work-dir", work,        "--monitor"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const RunResult r = pe::test::Run(argv, 300s);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::this_thread::sleep_for(100ms);  // the last TRUTH messages in flight
  Episode e;
  e.err = r.err;
  try {
    e.summary = nlohmann::json::parse(launch::LastLine(r.out));
  } catch (const std::exception&) {
    ADD_FAILURE() << "pe_run printed no JSON line: " << r.out << r.err;
  }
  e.truth = recorder.Ticks();
  e.truth_csv = ReadFile(work + "/truth.csv");
  EXPECT_GT(e.truth_csv.size(), 100u) << work;
  std::filesystem::remove_all(work);
  return e;
}

TEST(Episode, LockstepArenaEpisodeEndsWithAnOutcomeAndBothRobotsMove) {
  const Episode e = RunPeRun({"--seed", "3"});
  const std::set<std::string> outcomes = {"pursuer_won", "evader_won", "timeout"};
  ASSERT_TRUE(e.summary.contains("outcome"));
  EXPECT_TRUE(outcomes.count(e.summary["outcome"].get<std::string>())) << e.summary.dump();
  for (const char* key : {"sim_time_s", "wall_time_s", "evader_goal_distance_in",
                          "pursuer_evader_distance_in", "seed"}) {
    EXPECT_TRUE(e.summary.contains(key) && e.summary[key].is_number()) << key;
  }
  ASSERT_FALSE(e.truth.empty());
  const TruthTick& last = e.truth.back();
  ASSERT_EQ(last.travelled_m.size(), 2u);
  for (double travelled : last.travelled_m) EXPECT_GT(travelled, 3 * kRobotLengthM);
}

TEST(Episode, SameSeedGivesTheSameTruthAndAnotherSeedDoesNot) {
  const Episode a = RunPeRun({"--seed", "11"});
  const Episode b = RunPeRun({"--seed", "11"});
  const Episode c = RunPeRun({"--seed", "12"});
  // Compared on pe_sim's own record: a TRUTH message lost on a loaded machine is not a
  // difference between the episodes.
  ASSERT_GT(std::count(a.truth_csv.begin(), a.truth_csv.end(), '\n'), 20);
  EXPECT_TRUE(a.truth_csv == b.truth_csv) << "same seed, different ground truth";
  EXPECT_FALSE(a.truth_csv == c.truth_csv) << "different seeds, identical ground truth";
  EXPECT_EQ(a.summary["outcome"], b.summary["outcome"]);
}

TEST(Episode, LossyDuplicatingBusGivesTheSameEpisode) {
  const Episode clean = RunPeRun({"--seed", "21"});
  const Episode lossy = RunPeRun({"--seed", "21", "--sim-arg=--test-drop-frames", "--sim-arg=0.1",
                                  "--sim-arg=--test-drop-commands", "--sim-arg=0.1",
                                  "--sim-arg=--test-duplicate-frames", "--sim-arg=0.1"});
  EXPECT_EQ(clean.summary["outcome"], lossy.summary["outcome"]);
  EXPECT_EQ(clean.summary["sim_time_s"], lossy.summary["sim_time_s"]);
  EXPECT_TRUE(clean.truth_csv == lossy.truth_csv) << "lost packets changed the episode";
  ASSERT_TRUE(lossy.summary.contains("frames_resent"));
  EXPECT_GT(lossy.summary["frames_resent"].get<long>(), 0);
}

// By hand, as on a robot: configurations from `pe_run --write-configs`, agents started before the
// simulator; then one agent is killed and the episode must end `aborted`, naming it.
TEST(Episode, KilledAgentAbortsTheEpisodeNamingTheRobot) {
  const std::string dir = TempDir();
  const RunResult w = pe::test::Run({BinPath("pe_run"), kArena, "--write-configs", dir}, 30s);
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const std::string url = UniqueLcmUrl();
  TruthRecorder recorder(url);
  Process pursuer({BinPath("pe_agent"), "--role", "pursuer", "--id", "P1", "--config",
                   dir + "/agent_P1.yaml", "--lcm-url", url, "--quiet"});
  Process evader({BinPath("pe_agent"), "--role", "evader", "--id", "E1", "--config",
                  dir + "/agent_E1.yaml", "--lcm-url", url, "--quiet"});
  std::this_thread::sleep_for(200ms);
  Process sim({BinPath("pe_sim"), kArena, "--mode", "lockstep", "--lcm-url", url, "--quiet",
               "--monitor", "--silence-timeout-s", "2"});
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (recorder.LastTick() < 60 && std::chrono::steady_clock::now() < deadline && sim.Running()) {
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_GE(recorder.LastTick(), 60) << sim.Stderr();
  evader.Signal(SIGKILL);
  const auto killed_at = std::chrono::steady_clock::now();
  const auto code = sim.Wait(10s);
  ASSERT_TRUE(code.has_value()) << "pe_sim did not end the episode after the agent died";
  EXPECT_LT(std::chrono::steady_clock::now() - killed_at, 6s);
  const nlohmann::json result = nlohmann::json::parse(sim.LastStdoutLine());
  EXPECT_EQ(result["outcome"], "aborted");
  EXPECT_NE(result["reason"].get<std::string>().find("E1"), std::string::npos) << result.dump();
  EXPECT_EQ(*code, 3);
}

}  // namespace
}  // namespace pe::test
