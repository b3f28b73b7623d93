// pe_experiment end to end: a small experiment (two scenarios x three episodes of real processes),
// the shape of every output, counts that agree, -j independence and reproduction with pe_run.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/support/process.hpp"
#include "tools/launch/child_process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kExperiment = SourcePath("tests/experiment/data/small_experiment.yaml");

using Row = std::map<std::string, std::string>;

std::vector<Row> ReadCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<Row> rows;
  const auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    std::string cell;
    while (std::getline(ss, cell, ',')) out.push_back(cell);
    if (!l.empty() && l.back() == ',') out.emplace_back();
    return out;
  };
  if (std::getline(in, line)) header = split(line);
  while (std::getline(in, line)) {
    const auto cells = split(line);
    Row r;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

// The experiment runs once (twice: -j 1 and -j 2) and every check reads its outputs; ctest runs
// each TEST in a process of its own, so the checks are functions of one TEST, not a fixture.
void CheckShape(const std::string& one) {
  for (const char* f : {"table1.md", "table1.csv", "table1.json", "episodes.csv"}) {
    EXPECT_TRUE(fs::exists(one + "/" + f)) << f;
  }
  for (const char* png :
       {"fig5_paths_short_0pct.png", "fig5_paths_short_20pct.png", "fig6_behaviours.png"}) {
    const cv::Mat img = cv::imread(one + "/" + png);
    EXPECT_FALSE(img.empty()) << png;
  }
  const auto rows = ReadCsv(one + "/episodes.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (const Row& r : rows) {
    for (const char* key :
         {"scenario", "seed", "outcome", "sim_time_s", "evader_goal_distance_in",
          "pursuer_evader_distance_in", "pursuer_first_sighting_s", "evader_first_sighting_s",
          "pursuer_mean_prediction_error_in", "ticks", "pursuer_stalled_s", "evader_stalled_s",
          "pursuer_blocked_ticks", "evader_blocked_ticks", "pursuer_stuck_firings",
          "evader_stuck_firings", "pursuer_stalled_turning_s", "evader_stalled_turning_s"}) {
      EXPECT_TRUE(r.count(key)) << key;
    }
    // The navigation figures come from ground truth: one row a tick, stalls within the episode.
    EXPECT_NEAR(std::stod(r.at("ticks")) * 0.05, std::stod(r.at("sim_time_s")), 0.06);
    EXPECT_LE(std::stod(r.at("pursuer_stalled_s")), std::stod(r.at("sim_time_s")));
    EXPECT_GE(std::stod(r.at("pursuer_stalled_turning_s")), 0.0);
    EXPECT_LE(std::stod(r.at("pursuer_stalled_turning_s")), std::stod(r.at("pursuer_stalled_s")));
    EXPECT_LE(std::stoi(r.at("evader_blocked_ticks")), std::stoi(r.at("ticks")));
    EXPECT_NE(r.at("outcome"), "failed") << r.at("reason");
    EXPECT_NE(r.at("outcome"), "aborted") << r.at("reason");
    // Every episode accounts its time per behaviour: the pursuer's modes sum to the episode time.
    double pursuer_s = 0.0;
    for (const auto& [k, v] : r) {
      // Mode columns are pursuer_<mode>_s; the sighting time and the stall figure are not modes.
      if (k.rfind("pursuer_", 0) == 0 && k.size() > 2 && k.substr(k.size() - 2) == "_s" &&
          k != "pursuer_first_sighting_s" && k != "pursuer_stalled_s" &&
          k != "pursuer_stalled_turning_s" && !v.empty()) {
        pursuer_s += std::stod(v);
      }
    }
    EXPECT_NEAR(pursuer_s, std::stod(r.at("sim_time_s")), 0.2);
  }
  const std::string md = launch::ReadTextFile(one + "/table1.md");
  EXPECT_NE(md.find("The paper's Table I"), std::string::npos);
  EXPECT_NE(md.find("Wall time of the whole run"), std::string::npos);
}

void CheckCounts(const std::string& one) {
  const nlohmann::json table = nlohmann::json::parse(launch::ReadTextFile(one + "/table1.json"));
  const auto rows = ReadCsv(one + "/episodes.csv");
  ASSERT_EQ(table["scenarios"].size(), 2u);
  for (const auto& s : table["scenarios"]) {
    std::map<std::string, int> counted;
    for (const Row& r : rows) {
      if (r.at("scenario") == s["name"].get<std::string>()) ++counted[r.at("outcome")];
    }
    EXPECT_EQ(s["episodes"].get<int>(), 3);
    EXPECT_EQ(s["evader_wins"].get<int>(), counted["evader_won"]);
    EXPECT_EQ(s["pursuer_wins"].get<int>(), counted["pursuer_won"]);
    EXPECT_EQ(s["timeouts"].get<int>(), counted["timeout"]);
    EXPECT_EQ(s["aborted"].get<int>(), counted["aborted"] + counted["failed"]);
  }
}

void CheckReproduction(const std::string& one) {
  const auto rows = ReadCsv(one + "/episodes.csv");
  ASSERT_FALSE(rows.empty());
  const Row& row = rows.back();  // short_20pct, the last seed
  ASSERT_EQ(row.at("scenario"), "short_20pct");
  const RunResult r =
      pe::test::Run({BinPath("pe_run"), SourcePath("tests/experiment/data/short_20pct.yaml"),
                     "--seed", row.at("seed")},
                    120s);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(launch::LastLine(r.out));
  EXPECT_EQ(j["outcome"].get<std::string>(), row.at("outcome"));
  EXPECT_NEAR(j["sim_time_s"].get<double>(), std::stod(row.at("sim_time_s")), 1e-3);
  EXPECT_NEAR(j["evader_goal_distance_in"].get<double>(),
              std::stod(row.at("evader_goal_distance_in")), 1e-3);
  EXPECT_NEAR(j["pursuer_evader_distance_in"].get<double>(),
              std::stod(row.at("pursuer_evader_distance_in")), 1e-3);
}

TEST(Experiment, SmallExperimentEndToEnd) {
  const std::string one = TempDir() + "/j1";
  const std::string two = TempDir() + "/j2";
  const RunResult a =
      pe::test::Run({BinPath("pe_experiment"), kExperiment, "-j", "1", "--out", one}, 600s);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const RunResult b =
      pe::test::Run({BinPath("pe_experiment"), kExperiment, "-j", "2", "--out", two}, 600s);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  {
    SCOPED_TRACE("output shape");
    CheckShape(one);
  }
  {
    SCOPED_TRACE("table counts");
    CheckCounts(one);
  }
  EXPECT_EQ(launch::ReadTextFile(one + "/episodes.csv"),
            launch::ReadTextFile(two + "/episodes.csv"))
      << "-j 1 and -j 2 played different episodes";
  {
    SCOPED_TRACE("pe_run reproduces a row");
    CheckReproduction(one);
  }
}

// A simulator that dies without a result (pe_sim's crash hook) costs its episode, not the run:
// the episode is recorded as failed with the reason, its output is kept under failed/, the
// tables are still written, and the exit code says that something failed.
TEST(Experiment, ACrashedSimulatorIsRecordedAndItsOutputKept) {
  const std::string out = TempDir() + "/crash";
  const RunResult r =
      pe::test::Run({BinPath("pe_experiment"), kExperiment, "--episodes", "1", "-j", "2", "--out",
                     out, "--sim-arg=--test-crash-at-tick", "--sim-arg=100"},
                    300s);
  ASSERT_NE(r.exit_code, -999) << "hung";
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("2 of 2 episodes failed"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  const auto rows = ReadCsv(out + "/episodes.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const Row& row : rows) {
    EXPECT_EQ(row.at("outcome"), "failed");
    EXPECT_NE(row.at("reason").find("pe_sim exited"), std::string::npos) << row.at("reason");
    const std::string kept = out + "/failed/" + row.at("scenario") + "_" + row.at("seed");
    EXPECT_TRUE(fs::exists(kept + "/sim.err")) << kept;
    EXPECT_TRUE(fs::exists(kept + "/agent_P1.yaml")) << kept;
  }
  EXPECT_TRUE(fs::exists(out + "/table1.md"));
  EXPECT_FALSE(fs::exists(out + "/episodes_work"));
}

TEST(ExperimentInput, BadFilesAndFlagsExitTwoNamingThem) {
  const RunResult missing = pe::test::Run({BinPath("pe_experiment"), "/nonexistent/e.yaml"}, 30s);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/e.yaml"), std::string::npos) << missing.err;
  const std::string dir = TempDir();
  std::ofstream(dir + "/bad.yaml") << "episodes: many\nscenarios: []\n";
  const RunResult bad = pe::test::Run({BinPath("pe_experiment"), dir + "/bad.yaml"}, 30s);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("episodes"), std::string::npos) << bad.err;
  const RunResult flag = pe::test::Run({BinPath("pe_experiment"), kExperiment, "-j", "zero"}, 30s);
  EXPECT_EQ(flag.exit_code, 2);
}

// A pe_experiment with no pe_sim beside it (nor on PATH) stops before any episode, naming the
// command: it used to throw "cannot start pe_sim" in a worker thread (std::terminate, exit 134).
TEST(ExperimentInput, AMissingSimulatorExitsTwoNamingItBeforeAnyEpisode) {
  const std::string dir = TempDir();
  const std::string copy = dir + "/pe_experiment";
  fs::copy_file(BinPath("pe_experiment"), copy);
  fs::permissions(copy, fs::perms::owner_all);
  fs::create_symlink(BinPath("pe_agent"), dir + "/pe_agent");
  const std::string out = dir + "/out";
  const RunResult r = pe::test::Run(
      {"/usr/bin/env", "PATH=/usr/bin:/bin", copy, kExperiment, "--episodes", "1", "--out", out},
      30s);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("pe_sim: no such command beside " + dir), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/journal.jsonl")) << "an episode was started";
}

}  // namespace
}  // namespace pe::test
