// pe_bench_lockstep end to end: one episode of this build against the same build given as the
// baseline (--baseline-bin), and one with parked agents. Figures are checked for presence and
// sense, never against a time: speed is compared by running the benchmark, not by a test.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"

namespace pe {
namespace {

nlohmann::json LastJson(const std::string& text) {
  const std::size_t end = text.find_last_not_of('\n');
  const std::size_t start = text.rfind('\n', end);
  return nlohmann::json::parse(text.substr(start == std::string::npos ? 0 : start + 1));
}

TEST(BenchLockstep, ComparesThisBuildWithABaselineOnTheSameSeeds) {
  const std::string bin_dir =
      std::filesystem::path(test::BinPath("pe_bench_lockstep")).parent_path();
  const test::RunResult r = test::Run(
      {test::BinPath("pe_bench_lockstep"), test::SourcePath("maps/scenarios/arena_0pct.yaml"),
       "--episodes", "1", "--first-seed", "3", "--baseline-bin", bin_dir},
      std::chrono::seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = LastJson(r.out);
  for (const char* f : {"rtf", "rtf_whole", "startup_s", "tick_rtt_us", "cpu_ms_per_tick",
                        "ctx_switches_per_tick", "load_average", "baseline", "rtf_ratio"}) {
    EXPECT_TRUE(j.contains(f)) << f << " in " << j.dump();
  }
  EXPECT_GT(j.value("rtf", 0.0), 0.0);
  // The ticks alone run faster than the whole episode with its start-up.
  EXPECT_GE(j.value("rtf", 0.0), j.value("rtf_whole", 0.0));
  EXPECT_GT(j.value("startup_s", 0.0), 0.0);
  EXPECT_GT(j.value("cpu_ms_per_tick", 0.0), 0.0);
  EXPECT_GT(j.value("ctx_switches_per_tick", 0.0), 0.0);
  EXPECT_EQ(j["load_average"].size(), 2u);
  EXPECT_EQ(j["failed"], 0);
  ASSERT_TRUE(j["baseline"].is_object());
  EXPECT_GT(j["baseline"].value("rtf", 0.0), 0.0);
  EXPECT_EQ(j["baseline"]["failed"], 0);
  EXPECT_EQ(j["rtf_ratio_of"], "rtf");
  EXPECT_GT(j.value("rtf_ratio", 0.0), 0.0);
  // Both builds played the same seed: one line each.
  EXPECT_NE(r.out.find("this build seed 3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("baseline   seed 3"), std::string::npos) << r.out;
}

TEST(BenchLockstep, ParkedAgentsStillSenseAndMap) {
  const test::RunResult r =
      test::Run({test::BinPath("pe_bench_lockstep"), test::SourcePath("maps/scenarios/open.yaml"),
                 "--episodes", "1", "--pursuer-policy", "parked", "--evader-policy", "parked"},
                std::chrono::seconds(300));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = LastJson(r.out);
  EXPECT_EQ(j["pursuer_policy"], "parked");
  EXPECT_EQ(j["evader_policy"], "parked");
  EXPECT_NE(r.out.find("timeout"), std::string::npos) << "parked robots never meet: " << r.out;
  EXPECT_GT(j.value("cpu_ms_per_tick", 0.0), 0.0);
}

}  // namespace
}  // namespace pe
