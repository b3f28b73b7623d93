// pe_experiment --emit (#15 section 4, existing engines): the Slurm scripts run shard I in array
// task I with the user's flags and absolute paths, and merge after every shard; the GNU parallel
// script, run here on this machine, merges to the unsharded run's episodes.csv bit for bit
// (tests/experiment/data/tiny_experiment.yaml: two 3 s episodes). Both stop first, naming the
// fix, where LCM's multicast has no route.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>

#include "tests/support/process.hpp"
#include "tools/launch/child_process.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::string kExperiment = SourcePath("tests/experiment/data/small_experiment.yaml");
const std::string kRouteFix = "ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo";

void WriteExecutable(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  fs::remove(path);
  std::ofstream(path) << text;
  fs::permissions(path, fs::perms::owner_all);
}

RunResult Bash(const std::string& command, std::chrono::milliseconds timeout = 30s) {
  return pe::test::Run({"/bin/bash", "-c", command}, timeout);
}

// A folder with an `ip` whose route lookup fails, as on a machine without LCM's route.
std::string NoRouteBin(const std::string& root) {
  WriteExecutable(root + "/noroute/ip",
                  "#!/bin/sh\necho 'RTNETLINK answers: no route' >&2\nexit 2\n");
  return root + "/noroute";
}

TEST(ExperimentEmit, SlurmRunsShardITaskIWithTheUsersFlagsThenTheMergeAfterAll) {
  const std::string root = fs::canonical(TempDir()).string();
  // A copy of pe_experiment emits; the scripts then start it, replaced by a fake that records
  // its arguments (one a line) in $ARGS.
  fs::create_directories(root + "/bin");
  fs::copy_file(BinPath("pe_experiment"), root + "/bin/pe_experiment");
  const std::string rel = fs::relative(kExperiment, root).string();
  const RunResult e = Bash("cd " + root + " && bin/pe_experiment " + rel +
                           " --emit slurm --shards 3 --out out/ --episodes 2 --first-seed 7 -j 2"
                           " --set planner.clearance_margin_m=0.06 --no-flee"
                           " --sim-arg=--test-crash-at-tick --sim-arg=100");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string dir = root + "/out/slurm";
  EXPECT_NE(e.out.find(dir + "/submit.sh"), std::string::npos) << e.out;
  for (const char* f : {"submit.sh", "shards.sbatch", "merge.sbatch"}) {
    const RunResult n = pe::test::Run({"/bin/bash", "-n", dir + "/" + f});
    EXPECT_EQ(n.exit_code, 0) << f << ": " << n.err;
  }
  const std::string sbatch = launch::ReadTextFile(dir + "/shards.sbatch");
  EXPECT_NE(sbatch.find("#SBATCH --array=1-3\n"), std::string::npos) << sbatch;
  EXPECT_NE(sbatch.find("#SBATCH --cpus-per-task=2\n"), std::string::npos) << sbatch;
  EXPECT_NE(sbatch.find("#SBATCH --output=" + dir + "/logs/shard_%a.log\n"), std::string::npos);
  EXPECT_TRUE(fs::is_directory(dir + "/logs")) << "sbatch needs --output's folder to exist";

  WriteExecutable(root + "/bin/pe_experiment",
                  "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done > \"$ARGS\"\n");
  const std::string experiment = (fs::path(root) / rel).lexically_normal().string();
  const std::vector<std::string> user_flags = {experiment,
                                               "--jobs=2",
                                               "--episodes=2",
                                               "--first-seed=7",
                                               "--set=planner.clearance_margin_m=0.06",
                                               "--no-flee",
                                               "--sim-arg=--test-crash-at-tick",
                                               "--sim-arg=100"};
  const auto task = [&](const std::string& id, const std::string& env = "") {
    fs::remove(root + "/args");
    return Bash(env + " SLURM_ARRAY_TASK_ID=" + id + " ARGS=" + root + "/args bash " + dir +
                "/shards.sbatch");
  };
  for (int i = 1; i <= 3; ++i) {
    const RunResult t = task(std::to_string(i));
    ASSERT_EQ(t.exit_code, 0) << t.err;
    std::vector<std::string> expected = user_flags;
    expected.push_back("--shard=" + std::to_string(i) + "/3");
    expected.push_back("--out=" + root + "/out/shard_" + std::to_string(i));
    EXPECT_EQ(ReadLines(root + "/args"), expected) << "task " << i;
  }
  // A requeued task whose shard has a journal goes on from it.
  fs::create_directories(root + "/out/shard_2");
  std::ofstream(root + "/out/shard_2/journal.jsonl") << "{}\n";
  ASSERT_EQ(task("2").exit_code, 0);
  EXPECT_EQ(ReadLines(root + "/args").back(), "--resume");
  for (const char* bad : {"4", "0", "x"}) {
    const RunResult t = task(bad);
    EXPECT_EQ(t.exit_code, 2) << bad;
    EXPECT_NE(t.err.find("shard"), std::string::npos) << t.err;
    EXPECT_FALSE(fs::exists(root + "/args")) << bad;
  }
  const RunResult no_route = task("1", "PATH=" + NoRouteBin(root) + ":$PATH");
  EXPECT_EQ(no_route.exit_code, 2);
  EXPECT_NE(no_route.err.find(kRouteFix), std::string::npos) << no_route.err;
  EXPECT_FALSE(fs::exists(root + "/args")) << "a shard started without LCM's route";

  const RunResult m = Bash("ARGS=" + root + "/args bash " + dir + "/merge.sbatch");
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(ReadLines(root + "/args"),
            (std::vector<std::string>{"merge", root + "/out/shard_1", root + "/out/shard_2",
                                      root + "/out/shard_3", "--out=" + root + "/out"}));

  // submit.sh: the array first, then the merge depending on the array's job id.
  WriteExecutable(
      root + "/fakeslurm/sbatch",
      "#!/bin/sh\necho \"$*\" >> " + root +
          "/sbatch_calls\n"
          "case \"$*\" in *shards.sbatch) echo '4242;cluster1' ;; *) echo 4243 ;; esac\n");
  const RunResult s =
      Bash("PATH=" + root + "/fakeslurm:$PATH bash " + dir + "/submit.sh --partition=p");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(ReadLines(root + "/sbatch_calls"),
            (std::vector<std::string>{
                "--parsable --partition=p " + dir + "/shards.sbatch",
                "--parsable --dependency=afterok:4242 --partition=p " + dir + "/merge.sbatch"}));
  EXPECT_NE(s.out.find("4243"), std::string::npos) << s.out;
}

TEST(ExperimentEmit, BadEmitFlagsAreRefusedNamingWhatIsWrong) {
  const std::string out = TempDir() + "/out";
  const auto emit = [&](std::vector<std::string> flags) {
    std::vector<std::string> argv = {
        BinPath("pe_experiment"), kExperiment, "--episodes", "2", "--out", out};
    argv.insert(argv.end(), flags.begin(), flags.end());
    return pe::test::Run(argv);
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--shards", "2"}, "--emit"},
      {{"--emit", "slurm"}, "--shards"},
      {{"--emit", "pbs", "--shards", "2"}, "pbs"},
      {{"--emit", "slurm", "--shards", "5"}, "only 4 episodes"},
      {{"--emit", "slurm", "--shards", "2", "--sshlogin", "node1"}, "--sshlogin"},
      {{"--emit", "parallel", "--shards", "2", "--resume"}, "--resume"},
      {{"--emit", "parallel", "--shards", "2", "--shard", "1/2"}, "--shard"},
  };
  for (const auto& [flags, what] : cases) {
    const RunResult r = emit(flags);
    EXPECT_EQ(r.exit_code, 2) << flags.back() << ": " << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << what << " in " << r.err;
  }
  EXPECT_FALSE(fs::exists(out + "/slurm"));
  EXPECT_FALSE(fs::exists(out + "/parallel"));
}

TEST(ExperimentEmit, TheParallelScriptRunsTheShardsHereAndMergesToTheUnshardedRun) {
  if (Bash("command -v parallel").exit_code != 0) {
    if (std::getenv("CI") != nullptr) FAIL() << "GNU parallel is needed in CI (tools/setup.sh)";
    GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
  }
  // Two 3 s episodes, one a shard.
  const std::string tiny = SourcePath("tests/experiment/data/tiny_experiment.yaml");
  const std::string root = TempDir();
  const std::string par = root + "/par";
  const RunResult e = pe::test::Run({BinPath("pe_experiment"), tiny, "--emit", "parallel",
                                     "--shards", "2", "-j", "1", "--out", par});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const std::string run = par + "/parallel/run.sh";
  for (const std::string& f : {run, par + "/parallel/shard.sh"}) {
    const RunResult n = pe::test::Run({"/bin/bash", "-n", f});
    EXPECT_EQ(n.exit_code, 0) << f << ": " << n.err;
  }

  const RunResult no_route = Bash("PATH=" + NoRouteBin(root) + ":$PATH bash " + run);
  EXPECT_EQ(no_route.exit_code, 2);
  EXPECT_NE(no_route.err.find(kRouteFix), std::string::npos) << no_route.out << no_route.err;
  EXPECT_FALSE(fs::exists(par + "/shard_1")) << "a shard started without LCM's route";

  // The unsharded run meanwhile; both shards at once (GNU parallel options pass through run.sh).
  Process whole({BinPath("pe_experiment"), tiny, "-j", "1", "--out", root + "/whole"});
  const RunResult p = pe::test::Run({"/bin/bash", run, "--jobs", "2"}, 120s);
  ASSERT_EQ(p.exit_code, 0) << p.out << p.err;
  const std::optional<int> w = whole.Wait(120s);
  ASSERT_EQ(w, std::optional<int>(0)) << whole.Stderr();
  EXPECT_EQ(ReadLines(par + "/shard_1/journal.jsonl").size(), 2u);  // header + its one episode
  EXPECT_EQ(ReadLines(par + "/shard_2/journal.jsonl").size(), 2u);
  const std::string csv = launch::ReadTextFile(par + "/episodes.csv");
  EXPECT_EQ(ReadLines(par + "/episodes.csv").size(), 3u) << csv;
  EXPECT_EQ(csv, launch::ReadTextFile(root + "/whole/episodes.csv"));
  EXPECT_EQ(launch::ReadTextFile(par + "/table1.csv"),
            launch::ReadTextFile(root + "/whole/table1.csv"));
}

}  // namespace
}  // namespace pe::test
