#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tools/pe_experiment/episode_record.hpp"
#include "tools/pe_experiment/report.hpp"

namespace pe::experiment {
namespace {

std::string TempFile(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pe_motion_" + name)).string();
}

// A truth CSV of 5 s at 20 Hz: the pursuer drives at 0.5 m/s, the evader stands still and is
// blocked on every other tick of the first second.
std::string WriteTruth() {
  const std::string path = TempFile("truth.csv");
  std::ofstream out(path);
  out << "tick,t_s,P1_x_m,P1_y_m,P1_theta_rad,P1_blocked,E1_x_m,E1_y_m,E1_theta_rad,E1_blocked\n";
  out << "-1,0,1,1,0,0,5,5,0,0\n";
  for (int k = 0; k < 100; ++k) {
    const double t = (k + 1) * 0.05;
    out << k << "," << t << "," << 1 + 0.5 * t << ",1,0,0,5,5,0," << (k < 20 && k % 2 == 0) << "\n";
  }
  return path;
}

TEST(Motion, StalledTimeAndBlockedTicksComeFromTheTruth) {
  EpisodeRecord r;
  ReadTruthCsv(WriteTruth(), "P1", "E1", r);
  ASSERT_EQ(r.pursuer_path.size(), 101u);
  ComputeMotion(1.0, 1.0, r);
  EXPECT_EQ(r.pursuer_motion.ticks, 100);
  EXPECT_DOUBLE_EQ(r.pursuer_motion.stalled_s, 0.0);
  EXPECT_EQ(r.pursuer_motion.blocked_ticks, 0);
  EXPECT_EQ(r.evader_motion.blocked_ticks, 10);
  // Standing still from the first tick: every window after the first second stalls.
  EXPECT_NEAR(r.evader_motion.stalled_s, 4.95, 1e-6);
}

TEST(Motion, ADeclaredHoldIsLeftOutOfStalledTime) {
  EpisodeRecord r;
  ReadTruthCsv(WriteTruth(), "P1", "E1", r);
  r.evader.holds_s = {{0.0, 5.0}};
  ComputeMotion(1.0, 1.0, r);
  EXPECT_DOUBLE_EQ(r.evader_motion.stalled_s, 0.0);
}

TEST(Motion, TheAgentSummaryGivesFiringsAndHolds) {
  const std::string path = TempFile("summary.json");
  std::ofstream(path) << R"({"mode_time_s": {"evade": 3.0}, "stuck_firings": 4,
                           "holds_s": [[1.5, 2.5], [3.0, 3.25]]})";
  const AgentAccount a = ReadAgentSummary(path);
  EXPECT_EQ(a.stuck_firings, 4);
  ASSERT_EQ(a.holds_s.size(), 2u);
  EXPECT_DOUBLE_EQ(a.holds_s[1].second, 3.25);
}

}  // namespace
}  // namespace pe::experiment

namespace pe::experiment {
namespace {

std::string HeaderOf(const std::vector<EpisodeRecord>& records) {
  const std::string path = std::filesystem::temp_directory_path() / "pe_header_test.csv";
  WriteEpisodesCsv(records, path);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  std::filesystem::remove(path);
  return header;
}

// episodes.csv has one header for every run of an experiment: every mode of both roles, used or
// not (runs, and later shards, that saw different modes must still line up column for column).
TEST(EpisodesCsv, ModeColumnsAreFixedWhateverTheEpisodesDid) {
  EpisodeRecord explored;
  explored.pursuer.mode_time_s = {{"explore", 30.0}};
  explored.evader.mode_time_s = {{"go_to_goal", 30.0}};
  EpisodeRecord chased = explored;
  chased.pursuer.mode_time_s = {{"pursue", 5.0}, {"random_walk", 3.0}};
  chased.evader.mode_time_s = {{"flee", 4.0}};
  const std::string header = HeaderOf({explored});
  EXPECT_EQ(header, HeaderOf({chased}));
  EXPECT_EQ(header, HeaderOf({}));
  for (const char* column :
       {"pursuer_explore_s", "pursuer_smart_seeding_s", "pursuer_pursue_s", "pursuer_random_walk_s",
        "pursuer_last_sighting_s", "evader_go_to_goal_s", "evader_flee_s", "evader_evade_s",
        "evader_random_walk_s", "evader_run_away_s"}) {
    EXPECT_NE(header.find(std::string(",") + column + ","), std::string::npos) << column;
  }
}

}  // namespace
}  // namespace pe::experiment
