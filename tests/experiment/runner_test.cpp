// pe_experiment never loses a run and scales past one machine (#15 section 4): a run killed part
// way goes on with --resume and ends with the outputs of an uninterrupted run; a resume that is
// not the same run is refused; shards merge into the unsharded run's outputs, and a merge with a
// shard missing, twice, or from another commit or binary is refused. Small runs: two scenarios x
// two 15 s episodes (tests/experiment/data/small_experiment.yaml).

#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "tests/support/process.hpp"
#include "tools/launch/child_process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kExperiment = SourcePath("tests/experiment/data/small_experiment.yaml");

// Runs pe_experiment on the small experiment, 2 episodes per scenario, with `extra` flags.
RunResult Experiment(const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> argv = {
      BinPath("pe_experiment"), kExperiment, "--episodes", "2", "-j", "2", "--out", out};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return pe::test::Run(argv, 300s);
}

RunResult Merge(std::vector<std::string> dirs, const std::string& out) {
  std::vector<std::string> argv = {BinPath("pe_experiment"), "merge"};
  argv.insert(argv.end(), dirs.begin(), dirs.end());
  argv.push_back("--out");
  argv.push_back(out);
  return pe::test::Run(argv, 60s);
}

// Rewrites one field of a journal's header line.
void EditHeader(const std::string& journal, const std::string& key, const std::string& sub,
                const nlohmann::json& value) {
  std::vector<std::string> lines = ReadLines(journal);
  ASSERT_FALSE(lines.empty());
  nlohmann::json h = nlohmann::json::parse(lines[0]);
  if (sub.empty()) {
    h[key] = value;
  } else {
    h[key][sub] = value;
  }
  lines[0] = h.dump();
  std::ofstream out(journal, std::ios::binary | std::ios::trunc);
  for (const std::string& l : lines) out << l << "\n";
}

TEST(ExperimentJournal, AKilledRunResumesToTheUninterruptedRunsOutputs) {
  const std::string root = TempDir();
  const std::string fresh = root + "/fresh", killed = root + "/killed";
  const RunResult f = Experiment(fresh);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  ASSERT_EQ(ReadLines(fresh + "/journal.jsonl").size(), 5u);  // header + 4 episodes

  // -j 1, killed (SIGTERM) as soon as its first episode is in the journal.
  const std::string journal = killed + "/journal.jsonl";
  Process p({BinPath("pe_experiment"), kExperiment, "--episodes", "2", "-j", "1", "--out", killed});
  const auto deadline = std::chrono::steady_clock::now() + 120s;
  while (ReadLines(journal).size() < 2 && std::chrono::steady_clock::now() < deadline &&
         p.Running()) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_GE(ReadLines(journal).size(), 2u) << "no episode journaled: " << p.Stderr();
  p.Signal(SIGTERM);
  const std::optional<int> code = p.Wait(60s);
  ASSERT_TRUE(code.has_value()) << "hung after SIGTERM";
  EXPECT_EQ(*code, 130) << p.Stderr();
  EXPECT_NE(p.Stderr().find("--resume"), std::string::npos) << p.Stderr();
  EXPECT_FALSE(fs::exists(killed + "/episodes.csv"));
  const std::size_t kept = ReadLines(journal).size() - 1;
  ASSERT_GE(kept, 1u);
  ASSERT_LT(kept, 4u) << "the run ended before the kill; nothing left to resume";
  const std::string before = launch::ReadTextFile(journal);
  // A crash mid-write leaves a torn last line: resume must drop it.
  std::ofstream(journal, std::ios::app) << R"({"index":3,"scenario":"short_2)";

  const RunResult r = Experiment(killed, {"--resume"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("torn last line"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::to_string(kept) + " of 4 episodes are in the journal, " +
                       std::to_string(4 - kept) + " to play"),
            std::string::npos)
      << r.err;
  const std::string after = launch::ReadTextFile(journal);
  EXPECT_EQ(after.substr(0, before.size()), before) << "resume rewrote journaled episodes";
  const std::vector<std::string> lines = ReadLines(journal);
  ASSERT_EQ(lines.size(), 5u);
  std::set<std::size_t> indices;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    indices.insert(nlohmann::json::parse(lines[i]).at("index").get<std::size_t>());
  }
  EXPECT_EQ(indices, (std::set<std::size_t>{0, 1, 2, 3})) << "an episode played twice";
  EXPECT_EQ(launch::ReadTextFile(killed + "/episodes.csv"),
            launch::ReadTextFile(fresh + "/episodes.csv"));
  EXPECT_EQ(launch::ReadTextFile(killed + "/table1.csv"),
            launch::ReadTextFile(fresh + "/table1.csv"));
  EXPECT_TRUE(fs::exists(killed + "/fig6_behaviours.png"));

  // Everything is in the journal now: a second resume plays nothing and writes the same.
  const RunResult again = Experiment(killed, {"--resume"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("4 of 4 episodes are in the journal, 0 to play"), std::string::npos)
      << again.err;
  EXPECT_EQ(launch::ReadTextFile(killed + "/episodes.csv"),
            launch::ReadTextFile(fresh + "/episodes.csv"));
}

TEST(ExperimentJournal, AResumeOfADifferentRunIsRefusedNamingTheDifference) {
  const std::string root = TempDir();
  const std::string out = root + "/run";
  const RunResult f = pe::test::Run(
      {BinPath("pe_experiment"), kExperiment, "--episodes", "1", "-j", "2", "--out", out}, 300s);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const std::string journal = out + "/journal.jsonl";
  const nlohmann::json header = nlohmann::json::parse(ReadLines(journal).at(0));
  EXPECT_NE(header.at("commit").get<std::string>(), "");
  EXPECT_EQ(header.at("experiment").at("sha256").get<std::string>().size(), 64u);
  EXPECT_EQ(header.at("binary").at("sha256").get<std::string>().size(), 64u);
  EXPECT_EQ(header.at("flags").at("episodes").get<int>(), 1);
  EXPECT_EQ(header.at("flags").at("first-seed").get<int>(), 5);
  const std::string before = launch::ReadTextFile(journal);

  const auto resume = [&](std::vector<std::string> extra) {
    std::vector<std::string> argv = {
        BinPath("pe_experiment"), kExperiment, "--episodes", "1", "--out", out, "--resume"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return pe::test::Run(argv, 60s);
  };
  const RunResult same = resume({});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  const RunResult set = resume({"--set", "planner.clearance_margin_m=0.06"});
  EXPECT_EQ(set.exit_code, 2) << set.err;
  EXPECT_NE(set.err.find("flag --set"), std::string::npos) << set.err;
  const RunResult seed = resume({"--first-seed", "6"});
  EXPECT_EQ(seed.exit_code, 2) << seed.err;
  EXPECT_NE(seed.err.find("flag --first-seed"), std::string::npos) << seed.err;
  const RunResult ablation = resume({"--no-flee"});
  EXPECT_EQ(ablation.exit_code, 2) << ablation.err;
  EXPECT_NE(ablation.err.find("flag --no-flee"), std::string::npos) << ablation.err;
  const RunResult shard = resume({"--shard", "1/2"});
  EXPECT_EQ(shard.exit_code, 2) << shard.err;
  EXPECT_NE(shard.err.find("--shard"), std::string::npos) << shard.err;
  EXPECT_EQ(launch::ReadTextFile(journal), before) << "a refused resume touched the journal";

  EditHeader(journal, "commit", "", "0123456789ab");
  const RunResult commit = resume({});
  EXPECT_EQ(commit.exit_code, 2) << commit.err;
  EXPECT_NE(commit.err.find("commit"), std::string::npos) << commit.err;
  EditHeader(journal, "commit", "", header.at("commit"));
  EditHeader(journal, "experiment", "sha256", std::string(64, '0'));
  const RunResult file = resume({});
  EXPECT_EQ(file.exit_code, 2) << file.err;
  EXPECT_NE(file.err.find("experiment file hash"), std::string::npos) << file.err;

  const RunResult none = pe::test::Run(
      {BinPath("pe_experiment"), kExperiment, "--out", root + "/empty", "--resume"}, 30s);
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("no journal"), std::string::npos) << none.err;
  for (const char* bad : {"3/2", "0/2", "1/0", "x", "1/2/3"}) {
    const RunResult r = pe::test::Run(
        {BinPath("pe_experiment"), kExperiment, "--out", root + "/bad", "--shard", bad}, 30s);
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--shard"), std::string::npos) << r.err;
  }
}

TEST(ExperimentShards, MergedShardsEqualTheUnshardedRunAndBadMergesAreRefused) {
  const std::string root = TempDir();
  const std::string whole = root + "/whole", s1 = root + "/s1", s2 = root + "/s2";
  const RunResult w = Experiment(whole);
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const RunResult a = Experiment(s1, {"--shard", "1/2"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const RunResult b = Experiment(s2, {"--shard", "2/2"});
  ASSERT_EQ(b.exit_code, 0) << b.err;

  // Each shard records what produced it and plays every second job of the fixed order.
  for (const auto& [dir, first] : {std::pair{s1, 0u}, std::pair{s2, 1u}}) {
    const std::vector<std::string> lines = ReadLines(dir + "/journal.jsonl");
    ASSERT_EQ(lines.size(), 3u) << dir;
    const nlohmann::json h = nlohmann::json::parse(lines[0]);
    EXPECT_EQ(h.at("shard").at("count").get<int>(), 2);
    EXPECT_EQ(h.at("shard").at("index").get<unsigned>(), first + 1);
    EXPECT_EQ(h.at("experiment").at("sha256").get<std::string>().size(), 64u);
    EXPECT_EQ(h.at("binary").at("sha256").get<std::string>().size(), 64u);
    EXPECT_FALSE(h.at("binary").at("path").get<std::string>().empty());
    EXPECT_FALSE(h.at("commit").get<std::string>().empty());
    std::set<unsigned> indices;  // in the order the episodes ended
    for (std::size_t i = 1; i < lines.size(); ++i) {
      indices.insert(nlohmann::json::parse(lines[i]).at("index").get<unsigned>());
    }
    EXPECT_EQ(indices, (std::set<unsigned>{first, first + 2})) << dir;
  }

  const RunResult m = Merge({s1, s2}, root + "/merged");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(launch::ReadTextFile(root + "/merged/episodes.csv"),
            launch::ReadTextFile(whole + "/episodes.csv"));
  EXPECT_EQ(launch::ReadTextFile(root + "/merged/table1.csv"),
            launch::ReadTextFile(whole + "/table1.csv"));
  for (const char* f : {"table1.md", "table1.json", "fig5_paths_short_0pct.png",
                        "fig5_paths_short_20pct.png", "fig6_behaviours.png"}) {
    EXPECT_TRUE(fs::exists(root + "/merged/" + f)) << f;
  }
  // The order of the shards does not matter.
  const RunResult reversed = Merge({s2, s1}, root + "/reversed");
  ASSERT_EQ(reversed.exit_code, 0) << reversed.err;
  EXPECT_EQ(launch::ReadTextFile(root + "/reversed/episodes.csv"),
            launch::ReadTextFile(whole + "/episodes.csv"));

  const RunResult missing = Merge({s1}, root + "/m1");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  EXPECT_NE(missing.err.find("2 of 4 episodes are in no shard"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(root + "/m1/episodes.csv"));
  const RunResult twice = Merge({s1, s2, s1}, root + "/m2");
  EXPECT_EQ(twice.exit_code, 2) << twice.err;
  EXPECT_NE(twice.err.find("is in both"), std::string::npos) << twice.err;
  const RunResult overlap = Merge({whole, s2}, root + "/m3");
  EXPECT_EQ(overlap.exit_code, 2) << overlap.err;
  EXPECT_NE(overlap.err.find("is in both"), std::string::npos) << overlap.err;
  const RunResult into = Merge({s1, s2}, s2);
  EXPECT_EQ(into.exit_code, 2) << into.err;
  EXPECT_NE(into.err.find("one of the shards"), std::string::npos) << into.err;
  const RunResult gone = Merge({s1, root + "/nowhere"}, root + "/m4");
  EXPECT_EQ(gone.exit_code, 2) << gone.err;
  EXPECT_NE(gone.err.find("nowhere"), std::string::npos) << gone.err;

  // A shard from another commit, binary or experiment file is refused, naming which.
  const std::string other = root + "/other";
  fs::copy(s2, other, fs::copy_options::recursive);
  const nlohmann::json h = nlohmann::json::parse(ReadLines(s2 + "/journal.jsonl").at(0));
  const auto refused = [&](const std::string& what) {
    const RunResult r = Merge({s1, other}, root + "/m5");
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
  };
  EditHeader(other + "/journal.jsonl", "commit", "", "0123456789ab");
  refused("commit");
  EditHeader(other + "/journal.jsonl", "commit", "", h.at("commit"));
  EditHeader(other + "/journal.jsonl", "binary", "sha256", std::string(64, '0'));
  refused("binaries");
  EditHeader(other + "/journal.jsonl", "binary", "sha256", h.at("binary").at("sha256"));
  EditHeader(other + "/journal.jsonl", "experiment", "sha256", std::string(64, '0'));
  refused("experiment file hash");
}

}  // namespace
}  // namespace pe::test
