#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tools/pe_experiment/episode_record.hpp"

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
