// The run's journal (#15 section 4): records round-trip exactly, a torn last line is ignored and
// cut on reopening, and headers that differ say what differs.

#include "tools/pe_experiment/journal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "tools/pe_experiment/report.hpp"

namespace pe::experiment {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  std::string dir = (fs::temp_directory_path() / "pe_journal_XXXXXX").string();
  if (mkdtemp(dir.data()) == nullptr) throw std::runtime_error("mkdtemp");
  return dir + "/" + name;
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

EpisodeRecord SampleRecord() {
  EpisodeRecord r;
  r.scenario = "short_0pct";
  r.scenario_index = 1;
  r.seed = 7;
  r.outcome = "evader_won";
  r.reason = "the evader reached its goal, at last";
  r.sim_time_s = 12.345678901234567;
  r.wall_time_s = 1.0 / 3.0;
  r.evader_goal_distance_in = 0.1 + 0.2;
  r.pursuer_evader_distance_in = 123.456;
  for (int k = 0; k < 5; ++k) {
    r.pursuer_path.push_back({k * 0.05, Vec2(1.0 / (k + 3), 2.0 + k / 7.0)});
    r.evader_path.push_back({k * 0.05, Vec2(5.0 - k / 9.0, 1e-17 * k)});
    r.pursuer_blocked.push_back(k % 2 == 0);
    r.evader_blocked.push_back(k == 3);
  }
  r.pursuer_motion = {0.15, 2, 4};
  r.evader_motion = {0.0, 1, 4};
  r.pursuer.mode_time_s = {{"explore", 10.1}, {"pursue", 2.2}};
  r.pursuer.first_sighting_s = 3.3;
  r.pursuer.predictions = {{0.0, 0.12, Vec2(0.3, 0.7)}};  // checked: within the path
  r.pursuer.stuck_firings = 2;
  r.evader.mode_time_s = {{"go_to_goal", 12.3}};
  r.evader.holds_s = {{1.5, 2.5}};
  r.evader.first_sighting_s = std::nan("");  // written as null, read back as NaN
  return r;
}

TEST(Journal, ARecordRoundTripsToTheSameEpisodesCsv) {
  const EpisodeRecord r = SampleRecord();
  std::size_t index = 0;
  const EpisodeRecord back =
      RecordFromJson(nlohmann::json::parse(RecordToJson(r, 42).dump()), &index);
  EXPECT_EQ(index, 42u);
  EXPECT_EQ(back.sim_time_s, r.sim_time_s);  // exactly
  EXPECT_EQ(back.wall_time_s, r.wall_time_s);
  EXPECT_EQ(back.evader_goal_distance_in, r.evader_goal_distance_in);
  ASSERT_EQ(back.evader_path.size(), r.evader_path.size());
  EXPECT_EQ(back.evader_path[3].p, r.evader_path[3].p);
  EXPECT_EQ(back.pursuer_blocked, r.pursuer_blocked);
  EXPECT_EQ(back.evader.holds_s, r.evader.holds_s);
  EXPECT_TRUE(std::isnan(back.evader.first_sighting_s));
  ASSERT_TRUE(std::isfinite(r.MeanPredictionErrorIn()));
  EXPECT_EQ(back.MeanPredictionErrorIn(), r.MeanPredictionErrorIn());
  const std::string a = TempPath("a.csv"), b = TempPath("b.csv");
  WriteEpisodesCsv({r}, a);
  WriteEpisodesCsv({back}, b);
  EXPECT_EQ(ReadAll(a), ReadAll(b));
}

TEST(Journal, ATornLastLineIsIgnoredAndCutOnReopening) {
  const std::string path = TempPath(kJournalName);
  const nlohmann::json header = {{"pe_experiment_journal", 1}, {"commit", "abc"}};
  {
    JournalWriter w(path, header);
    w.Append(RecordToJson(SampleRecord(), 0));
    w.Append(RecordToJson(SampleRecord(), 1));
  }
  const std::string whole = ReadAll(path);
  {
    std::ofstream(path, std::ios::app) << R"({"index":2,"scenario":"short_)";  // a crash
  }
  JournalContents c = ReadJournal(path);
  EXPECT_TRUE(c.torn_tail);
  EXPECT_EQ(c.header, header);
  ASSERT_EQ(c.records.size(), 2u);
  EXPECT_EQ(c.records[1].first, 1u);
  EXPECT_EQ(c.good_bytes, whole.size());
  {
    JournalWriter w(path, nullptr, c.good_bytes);
    w.Append(RecordToJson(SampleRecord(), 2));
  }
  c = ReadJournal(path);
  EXPECT_FALSE(c.torn_tail);
  ASSERT_EQ(c.records.size(), 3u);
  EXPECT_EQ(ReadAll(path).substr(0, whole.size()), whole);
}

TEST(Journal, ACorruptCompleteLineOrAMissingHeaderIsBadInput) {
  const std::string path = TempPath(kJournalName);
  std::ofstream(path) << R"({"pe_experiment_journal":1})"
                      << "\nnot json\n";
  EXPECT_THROW(ReadJournal(path), InputError);
  std::ofstream(path) << R"({"index":0})"
                      << "\n";
  EXPECT_THROW(ReadJournal(path), InputError);
  EXPECT_THROW(ReadJournal(path + ".missing"), InputError);
}

TEST(Journal, HeaderDifferencesNameWhatDiffers) {
  const nlohmann::json a = {
      {"pe_experiment_journal", 1},
      {"experiment", {{"path", "/a/e.yaml"}, {"sha256", "11"}, {"scenarios", {{"s", "22"}}}}},
      {"commit", "abc"},
      {"binary", {{"path", "/a/pe_experiment"}, {"sha256", "33"}}},
      {"flags", {{"episodes", 2}, {"set", nlohmann::json::array()}}},
      {"shard", {{"index", 1}, {"count", 2}}}};
  nlohmann::json b = a;
  b["experiment"]["path"] = "/b/e.yaml";  // paths are not compared
  b["binary"]["path"] = "/b/pe_experiment";
  EXPECT_TRUE(HeaderDifferences(a, b, true).empty());
  b["shard"]["index"] = 2;
  EXPECT_TRUE(HeaderDifferences(a, b, false).empty());
  ASSERT_EQ(HeaderDifferences(a, b, true).size(), 1u);
  EXPECT_NE(HeaderDifferences(a, b, true)[0].find("--shard"), std::string::npos);
  b = a;
  b["commit"] = "def";
  b["flags"]["set"] = {"planner.x=1"};
  b["experiment"]["sha256"] = "12";
  b["binary"]["sha256"] = "34";
  std::string all;
  for (const std::string& d : HeaderDifferences(a, b, true)) all += d + "\n";
  for (const char* what : {"commit", "flag --set", "experiment file hash", "binaries"}) {
    EXPECT_NE(all.find(what), std::string::npos) << what << " in " << all;
  }
}

}  // namespace
}  // namespace pe::experiment
