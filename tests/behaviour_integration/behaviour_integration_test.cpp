// Behaviour integration (issues 3, 4, 5): whole lockstep episodes as real processes (pe_run:
// pe_sim and two pe_agent), 20 seeds each, two episodes at a time, each on its own LCM URL.
// The success counts and median times are printed and recorded as test properties.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "tests/support/process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

constexpr int kSeeds = 20;
constexpr int kThreads = 2;  // the machine's two cores; each episode is three processes

const std::string kArenaAlone =
    SourcePath("tests/behaviour_integration/data/arena_pursuer_boxed.yaml");
const std::string kOpen60 = SourcePath("tests/behaviour_integration/data/open_60s.yaml");
const std::string kArena = SourcePath("maps/scenarios/arena_0pct.yaml");
const std::string kTrap = SourcePath("tests/behaviour_integration/data/trap_slot.yaml");

struct EpisodeRun {
  std::int64_t seed = 0;
  int exit_code = -1;
  nlohmann::json result;                          // pe_run's JSON line
  std::map<std::string, nlohmann::json> summary;  // role -> the agent's --summary-out JSON
  std::string work_dir;
  std::string err;

  std::string outcome() const {
    return result.contains("outcome") ? result["outcome"].get<std::string>() : "none";
  }
  double sim_time_s() const {
    return result.contains("sim_time_s") ? result["sim_time_s"].get<double>() : -1.0;
  }
};

std::optional<nlohmann::json> ReadJson(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

EpisodeRun RunOne(const std::string& scenario, std::int64_t seed,
                  const std::vector<std::string>& extra) {
  EpisodeRun run;
  run.seed = seed;
  run.work_dir = TempDir();
  std::vector<std::string> argv = {BinPath("pe_run"),    scenario,     "--seed",
                                   std::to_string(seed), "--lcm-url",  UniqueLcmUrl(),
                                   "--work-dir",         run.work_dir, "--record",
                                   "--timeout-s",        "500"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const RunResult r = Run(argv, 560s);
  run.exit_code = r.exit_code;
  run.err = r.err;
  try {
    run.result = nlohmann::json::parse(launch::LastLine(r.out));
  } catch (const std::exception&) {
    run.result = nlohmann::json::object();
  }
  for (const auto& entry : std::filesystem::directory_iterator(run.work_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("summary_", 0) != 0) continue;
    if (const auto j = ReadJson(entry.path()); j && j->contains("role")) {
      run.summary[(*j)["role"].get<std::string>()] = *j;
    }
  }
  return run;
}

// Seeds 1..kSeeds on kThreads threads; results in seed order.
std::vector<EpisodeRun> RunSeeds(const std::string& scenario,
                                 const std::vector<std::string>& extra) {
  std::vector<EpisodeRun> runs(kSeeds);
  std::atomic<int> next{0};
  std::vector<std::thread> workers;
  for (int t = 0; t < kThreads; ++t) {
    workers.emplace_back([&] {
      for (int i = next++; i < kSeeds; i = next++) runs[i] = RunOne(scenario, i + 1, extra);
    });
  }
  for (std::thread& w : workers) w.join();
  return runs;
}

double Median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Counts the runs that `won` accepts, reports them with the median time of the wins, and removes
// the work folders of the wins (the others stay for reading: their paths are in the failures).
int CountAndReport(const char* what, std::vector<EpisodeRun>& runs,
                   const std::function<bool(const EpisodeRun&)>& won) {
  std::vector<double> times;
  std::ostringstream failures;
  for (const EpisodeRun& r : runs) {
    if (won(r)) {
      times.push_back(r.sim_time_s());
      std::error_code ec;
      std::filesystem::remove_all(r.work_dir, ec);
    } else {
      failures << "  seed " << r.seed << ": " << r.outcome() << " at " << r.sim_time_s()
               << " s (exit " << r.exit_code << ", kept in " << r.work_dir << ")\n";
    }
  }
  const int wins = static_cast<int>(times.size());
  std::cout << what << ": " << wins << "/" << runs.size() << " seeds, median " << Median(times)
            << " s simulated\n"
            << failures.str();
  ::testing::Test::RecordProperty("successes", wins);
  ::testing::Test::RecordProperty("median_time_s", std::to_string(Median(times)));
  return wins;
}

// Modes with time spent in them, over all runs, for one role.
std::set<std::string> ModesUsed(const std::vector<EpisodeRun>& runs, const std::string& role) {
  std::set<std::string> used;
  for (const EpisodeRun& r : runs) {
    const auto it = r.summary.find(role);
    if (it == r.summary.end() || !it->second.contains("mode_time_s")) continue;
    for (const auto& [mode, seconds] : it->second["mode_time_s"].items()) {
      if (seconds.get<double>() > 0.0) used.insert(mode);
    }
  }
  return used;
}

// Issue 3: the evader alone (the pursuer parked out of reach) reaches its goal through the
// arena's traps, for every seed.
TEST(BehaviourIntegration, EvaderAloneReachesItsGoalInTheArenaForEverySeed) {
  std::vector<EpisodeRun> runs = RunSeeds(kArenaAlone, {"--pursuer-policy", "parked"});
  for (const EpisodeRun& r : runs) {
    ASSERT_TRUE(r.summary.count("evader")) << "seed " << r.seed << ": no evader summary";
    // It ran its own behaviour layer (go_to_goal), not a scripted policy.
    EXPECT_GT(r.summary.at("evader")["mode_time_s"].value("go_to_goal", 0.0), 0.0);
  }
  const int wins = CountAndReport("evader alone, arena", runs,
                                  [](const EpisodeRun& r) { return r.outcome() == "evader_won"; });
  EXPECT_EQ(wins, kSeeds);
}

// Issue 4: against a scripted evader at the pursuer's speed on the open map, the pursuer
// captures it within 60 simulated seconds, for every seed.
void ExpectCapturesScriptedEvader(const std::string& policy) {
  std::vector<EpisodeRun> runs = RunSeeds(kOpen60, {"--evader-policy", policy});
  const int wins = CountAndReport(
      ("pursuer vs " + policy + " evader, open map").c_str(), runs,
      [](const EpisodeRun& r) { return r.outcome() == "pursuer_won" && r.sim_time_s() <= 60.0; });
  EXPECT_EQ(wins, kSeeds);
}

// The line evader drives straight legs and bounces off walls (agent/policies/policy.hpp); before it
// bounced, Algorithm 2 froze it in the first corner it met, out of the scanner's range.
TEST(BehaviourIntegration, PursuerCapturesLineEvaderWithin60SecondsForEverySeed) {
  ExpectCapturesScriptedEvader("line");
}

TEST(BehaviourIntegration, PursuerCapturesCircleEvaderWithin60SecondsForEverySeed) {
  ExpectCapturesScriptedEvader("circle");
}

// Issue 14: the random walk is the fallback for a real trap. Wedged nose-first in a dead-end slot
// it can neither drive on in nor turn round in, the evader is found stuck where it started, and
// the walk gets it out: it reaches its goal below the slot, for every seed.
TEST(BehaviourIntegration, RandomWalkGetsTheEvaderOutOfADeadEndSlotForEverySeed) {
  std::vector<EpisodeRun> runs = RunSeeds(kTrap, {"--pursuer-policy", "parked"});
  for (const EpisodeRun& r : runs) {
    ASSERT_TRUE(r.summary.count("evader")) << "seed " << r.seed << ": no evader summary";
    const nlohmann::json& e = r.summary.at("evader");
    EXPECT_GE(e.value("stuck_firings", 0), 1) << "seed " << r.seed;
    EXPECT_GT(e["mode_time_s"].value("random_walk", 0.0), 0.0) << "seed " << r.seed;
    ASSERT_FALSE(e["stuck_events"].empty()) << "seed " << r.seed;
    // The first firing is in the slot (inside x 3.63-4.01 m, mouth at y 4.57 m).
    const nlohmann::json& first = e["stuck_events"][0];
    EXPECT_NEAR(first["x_m"].get<double>(), 3.82, 0.19) << "seed " << r.seed;
    EXPECT_GT(first["y_m"].get<double>(), 4.57) << "seed " << r.seed;
  }
  const int wins = CountAndReport("evader out of a dead-end slot", runs,
                                  [](const EpisodeRun& r) { return r.outcome() == "evader_won"; });
  EXPECT_EQ(wins, kSeeds);
}

// Issue 5: pursuer against evader in the arena, both behaviour layers: every episode ends with
// an outcome, and across the seeds every mode of both layers is used but the random walk, which
// a robot that navigates well need not use there (it has its own trap scenario above).
TEST(BehaviourIntegration, PursuerAgainstEvaderInTheArenaUsesEveryMode) {
  std::vector<EpisodeRun> runs = RunSeeds(kArena, {});
  std::map<std::string, int> outcomes;
  const std::set<std::string> ends = {"pursuer_won", "evader_won", "timeout"};
  for (const EpisodeRun& r : runs) {
    ++outcomes[r.outcome()];
    EXPECT_TRUE(ends.count(r.outcome())) << "seed " << r.seed << ": " << r.result.dump() << "\n"
                                         << r.err;
    EXPECT_TRUE(r.summary.count("pursuer") && r.summary.count("evader"))
        << "seed " << r.seed << ": missing an agent summary in " << r.work_dir;
  }
  for (const auto& [outcome, n] : outcomes) std::cout << outcome << ": " << n << "\n";
  std::vector<double> times;
  for (const EpisodeRun& r : runs) times.push_back(r.sim_time_s());
  std::cout << "median episode " << Median(times) << " s simulated\n";

  const std::set<std::string> evader = ModesUsed(runs, "evader");
  const std::set<std::string> pursuer = ModesUsed(runs, "pursuer");
  for (const char* mode : {"go_to_goal", "flee", "evade"}) {
    EXPECT_TRUE(evader.count(mode)) << "no evader used " << mode << " in " << kSeeds << " seeds";
  }
  for (const char* mode : {"explore", "pursue", "smart_seeding"}) {
    EXPECT_TRUE(pursuer.count(mode)) << "no pursuer used " << mode << " in " << kSeeds << " seeds";
  }
  if (!::testing::Test::HasFailure()) {
    for (const EpisodeRun& r : runs) {
      std::error_code ec;
      std::filesystem::remove_all(r.work_dir, ec);
    }
  }
}

}  // namespace
}  // namespace pe::test
