// pe_bench_chase end to end: two short cells of two episodes, with -j 2 and -j 1. Each episode
// runs on an LCM URL of its own (the launcher's FreshLcmUrl); every wait is bounded.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/process.hpp"

namespace pe {
namespace {

std::vector<nlohmann::json> Lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

test::RunResult Bench(const std::string& jobs, const std::string& out_dir) {
  return test::Run(
      {test::BinPath("pe_bench_chase"), "--cells",
       "arena_survive_p20_intelligent_ours_dall,arena_survive_p20_intelligent_naive_dall",
       "--episodes", "2", "--time-limit-s", "4", "-j", jobs, "--out", out_dir, "--maps",
       test::SourcePath("maps")},
      std::chrono::seconds(240));
}

TEST(BenchChase, SmallGridGivesTheSameLinesWithOneOrTwoJobs) {
  const std::string dir = test::TempDir();
  const test::RunResult two = Bench("2", dir + "/j2");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const test::RunResult one = Bench("1", dir + "/j1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(two.out, one.out);  // lockstep episodes are deterministic

  const std::vector<nlohmann::json> lines = Lines(two.out);
  ASSERT_EQ(lines.size(), 3u);  // two cells, one comparison
  for (int i = 0; i < 2; ++i) {
    const nlohmann::json& c = lines[i];
    EXPECT_EQ(c["type"], "cell");
    for (const char* f : {"cell", "map", "intent", "evader", "pursuer", "pursuer_speed_in_s",
                          "evader_speed_in_s", "distances_in", "time_limit_s", "first_seed",
                          "last_seed", "episodes", "captures", "capture_rate", "capture_rate_ci95",
                          "median_time_to_capture_s", "in_sight_fraction", "starts_fingerprint"}) {
      EXPECT_TRUE(c.contains(f)) << f;
    }
    EXPECT_EQ(c["episodes"], 2);
    EXPECT_EQ(c["finished"], 2);
    EXPECT_EQ(c["first_seed"], 1);
    EXPECT_EQ(c["last_seed"], 2);
    EXPECT_EQ(c["pursuer_speed_in_s"], 36.0);
    const double rate = c["capture_rate"];
    EXPECT_GE(rate, 0.0);
    EXPECT_LE(rate, 1.0);
    EXPECT_LE(c["capture_rate_ci95"][0].get<double>(), rate);
    EXPECT_GE(c["capture_rate_ci95"][1].get<double>(), rate);
    const double sight = c["in_sight_fraction"];
    EXPECT_GT(sight, 0.0);  // they start in sight
    EXPECT_LE(sight, 1.0);
  }
  EXPECT_EQ(lines[0]["pursuer"], "ours");
  EXPECT_EQ(lines[1]["pursuer"], "naive");
  // Same seeds, same starts in both variants.
  EXPECT_EQ(lines[0]["starts_fingerprint"], lines[1]["starts_fingerprint"]);
  const nlohmann::json& cmp = lines[2];
  EXPECT_EQ(cmp["type"], "comparison");
  EXPECT_EQ(cmp["pairs"], 2);
  EXPECT_GE(cmp["mcnemar_p"].get<double>(), 0.0);
  EXPECT_LE(cmp["mcnemar_p"].get<double>(), 1.0);
  for (const char* f : {"results.md", "cells.jsonl", "episodes.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/j2/" + f)) << f;
  }
}

TEST(BenchChase, BadInputExitsTwoNamingTheFlag) {
  const test::RunResult r = test::Run({test::BinPath("pe_bench_chase"), "--cells", "nowhere"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--cells: unknown cell 'nowhere'"), std::string::npos) << r.err;
  const test::RunResult l = test::Run({test::BinPath("pe_bench_chase"), "--list"});
  EXPECT_EQ(l.exit_code, 0);
  EXPECT_NE(l.out.find("open_survive_p20_intelligent_ours_d150  (required)"), std::string::npos);
}

}  // namespace
}  // namespace pe
