// A process dies: an agent SIGKILLed under pe_run aborts the episode naming the robot, and the
// log stays readable to its end; a killed simulator leaves the agents commanding zero and then
// exiting on their own; pe_run leaves no process behind after any of these, nor after Ctrl-C or
// its own SIGKILL.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>
#include <pe/episode_status_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/world_state_t.hpp>
#include <set>

#include "tests/reliability/rel_support.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

// The newest tick heard on TRUTH so far (-1 before the first).
std::int64_t LastTruthTick(RawListener& truth) {
  const auto states = truth.Decoded<pe::world_state_t>("TRUTH");
  return states.empty() ? -1 : states.back().tick;
}

pid_t FindPid(const std::string& url, const std::string& kind, const std::string& also = "") {
  for (const auto& p : EpisodeProcesses(url)) {
    if (p.kind == kind && p.cmdline.find(also) != std::string::npos) return p.pid;
  }
  return -1;
}

struct LogSummary {
  int events = 0;
  bool read_to_end = false;  // the reader stopped exactly at the end of the file
  std::vector<pe::episode_status_t> episodes;
};

LogSummary ReadLog(const std::string& path) {
  LogSummary s;
  lcm::LogFile log(path, "r");
  if (!log.good()) return s;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    ++s.events;
    if (e->channel == "EPISODE") {
      pe::episode_status_t m;
      if (m.decode(e->data, 0, e->datalen) >= 0) s.episodes.push_back(m);
    }
  }
  struct stat st {};
  stat(path.c_str(), &st);
  s.read_to_end = std::ftell(log.getFilePtr()) == static_cast<long>(st.st_size);
  return s;
}

TEST(ProcessDeath, KilledAgentUnderPeRunAbortsNamingItAndTheLogReadsToTheEnd) {
  const std::string url = UniqueLcmUrl();
  const std::string log = TempDir() + "/episode.lcmlog";
  RawListener truth(url, "TRUTH");
  ASSERT_TRUE(truth.good());
  Process run({BinPath("pe_run"), ArenaScenario(), "--seed", "5", "--lcm-url", url, "--log", log,
               "--sim-arg=--silence-timeout-s", "--sim-arg=2"});
  ASSERT_TRUE(WaitUntil([&] { return LastTruthTick(truth) >= 40 || !run.Running(); }, 60s))
      << run.Stderr();
  ASSERT_TRUE(run.Running()) << "the episode ended before the kill: " << run.Stdout();
  const pid_t evader = FindPid(url, "pe_agent", "--id E1");
  ASSERT_GT(evader, 0) << Describe(EpisodeProcesses(url));
  ASSERT_EQ(kill(evader, SIGKILL), 0);
  const auto killed_at = std::chrono::steady_clock::now();

  const auto code = run.Wait(20s);
  ASSERT_TRUE(code.has_value()) << "pe_run did not end after the agent died";
  EXPECT_LT(std::chrono::steady_clock::now() - killed_at, 10s);
  EXPECT_EQ(*code, 3) << run.Stderr();
  const nlohmann::json summary = nlohmann::json::parse(run.LastStdoutLine());
  EXPECT_EQ(summary["outcome"], "aborted");
  EXPECT_NE(summary.value("reason", "").find("E1"), std::string::npos) << summary.dump();
  EXPECT_TRUE(LeftBehind(url, 3s).empty()) << Describe(EpisodeProcesses(url));

  const LogSummary s = ReadLog(log);
  EXPECT_TRUE(s.read_to_end) << "the log does not read to its end";
  EXPECT_GT(s.events, 100);
  ASSERT_FALSE(s.episodes.empty());
  EXPECT_EQ(s.episodes.back().state, int{pe::episode_status_t::ABORTED});
  EXPECT_NE(s.episodes.back().reason.find("E1"), std::string::npos) << s.episodes.back().reason;
}

TEST(ProcessDeath, KilledSimulatorLeavesAgentsCommandingZeroAndExitingOnTheirOwn) {
  const AgentConfigs cfg = WriteConfigs(ArenaScenario(), "6", {"watchdog.exit_after_silence_s=2"});
  const std::string url = UniqueLcmUrl();
  RawListener motors(url, "MOTOR_.*|TRUTH");
  ASSERT_TRUE(motors.good());
  Process pursuer(AgentArgv("pursuer", "P1", cfg.pursuer_yaml, url));
  Process evader(AgentArgv("evader", "E1", cfg.evader_yaml, url));
  Process sim({BinPath("pe_sim"), ArenaScenario(), "--mode", "lockstep", "--seed", "6", "--lcm-url",
               url, "--quiet", "--monitor"});
  ASSERT_TRUE(WaitUntil([&] { return LastTruthTick(motors) >= 40 || !sim.Running(); }, 60s));
  ASSERT_TRUE(sim.Running()) << sim.Stdout();
  sim.Signal(SIGKILL);
  ASSERT_TRUE(sim.Wait(5s).has_value());
  const auto killed_at = std::chrono::steady_clock::now();

  // Each agent's frame watchdog commands zero, and after exit_after_silence_s it exits cleanly.
  for (Process* agent : {&pursuer, &evader}) {
    const auto code = agent->Wait(15s);
    ASSERT_TRUE(code.has_value()) << "an agent kept running after the simulator died";
    EXPECT_EQ(*code, 0) << agent->Stderr();
  }
  const auto waited = std::chrono::steady_clock::now() - killed_at;
  EXPECT_GE(waited, 1500ms) << "agents should wait exit_after_silence_s before exiting";
  EXPECT_LT(waited, 12s);
  for (const std::string id : {"P1", "E1"}) {
    const auto cmds = motors.Decoded<pe::motor_command_t>("MOTOR_" + id);
    ASSERT_FALSE(cmds.empty()) << id;
    EXPECT_EQ(cmds.back().left, 0.0) << id;
    EXPECT_EQ(cmds.back().right, 0.0) << id;
  }
  EXPECT_TRUE(LeftBehind(url, 2s).empty()) << Describe(EpisodeProcesses(url));
}

// An agent that exits at start-up (here robot E1's pe_agent refusing its configuration: a
// pe_agent beside a copy of pe_run breaks that configuration's seed, then runs the real one) ends
// pe_run at once, with the agent's exit code and its message; pe_run used to wait for pe_sim's
// 30 s start-up timeout and report the robot as silent.
TEST(ProcessDeath, AnAgentExitingAtStartUpEndsPeRunAtOnceWithItsCodeAndMessage) {
  namespace fs = std::filesystem;
  const std::string dir = TempDir();
  fs::copy_file(BinPath("pe_run"), dir + "/pe_run");
  fs::permissions(dir + "/pe_run", fs::perms::owner_all);
  fs::create_symlink(BinPath("pe_sim"), dir + "/pe_sim");
  {
    std::ofstream agent(dir + "/pe_agent");
    agent << "#!/bin/sh\n"
          << "for a in \"$@\"; do [ \"$prev\" = --config ] && cfg=$a; prev=$a; done\n"
          << "case \"$cfg\" in *agent_E1.yaml) sed -i 's/^seed: .*/seed: -1/' \"$cfg\";; esac\n"
          << "exec " << BinPath("pe_agent") << " \"$@\"\n";
  }
  fs::permissions(dir + "/pe_agent", fs::perms::owner_all);
  const std::string url = UniqueLcmUrl();
  Process run({dir + "/pe_run", ArenaScenario(), "--lcm-url", url, "--work-dir", dir + "/work"});
  const auto started = std::chrono::steady_clock::now();
  const auto code = run.Wait(15s);
  ASSERT_TRUE(code.has_value()) << "pe_run waited on after the agent exited";
  EXPECT_LT(std::chrono::steady_clock::now() - started, 10s);
  EXPECT_EQ(*code, 1) << run.Stderr();
  const nlohmann::json summary = nlohmann::json::parse(run.LastStdoutLine());
  EXPECT_EQ(summary["outcome"], "failed");
  const std::string failure = summary.value("failure", "");
  EXPECT_NE(failure.find("robot E1 (pe_agent) exited with code 2"), std::string::npos) << failure;
  EXPECT_NE(failure.find("seed: expected an unsigned 64-bit integer"), std::string::npos)
      << failure;
  EXPECT_NE(run.Stderr().find(failure), std::string::npos) << run.Stderr();
  EXPECT_TRUE(LeftBehind(url, 3s).empty()) << Describe(EpisodeProcesses(url));
}

// Ctrl-C reaches pe_run as SIGINT: the episode ends, and the simulator, the agents and the
// logger are all gone.
TEST(ProcessDeath, SigintToPeRunEndsEverythingItStarted) {
  const std::string url = UniqueLcmUrl();
  const std::string log = TempDir() + "/episode.lcmlog";
  RawListener truth(url, "TRUTH");
  Process run({BinPath("pe_run"), ArenaScenario(), "--seed", "7", "--lcm-url", url, "--log", log});
  ASSERT_TRUE(WaitUntil([&] { return LastTruthTick(truth) >= 20 || !run.Running(); }, 60s));
  ASSERT_TRUE(run.Running());
  std::multiset<std::string> kinds;
  for (const auto& p : EpisodeProcesses(url)) {
    if (p.kind != "pe_run") kinds.insert(p.kind);
  }
  EXPECT_EQ(kinds, (std::multiset<std::string>{"pe_log", "pe_agent", "pe_agent", "pe_sim"}))
      << Describe(EpisodeProcesses(url));
  run.Signal(SIGINT);
  const auto code = run.Wait(15s);
  ASSERT_TRUE(code.has_value()) << "pe_run did not end on SIGINT";
  EXPECT_EQ(*code, 130) << run.Stderr();
  EXPECT_TRUE(LeftBehind(url, 2s).empty()) << Describe(EpisodeProcesses(url));
  EXPECT_TRUE(ReadLog(log).read_to_end);
}

// Even a launcher that is killed outright takes its children with it (PR_SET_PDEATHSIG).
TEST(ProcessDeath, SigkillToPeRunTakesItsChildrenWithIt) {
  const std::string url = UniqueLcmUrl();
  RawListener truth(url, "TRUTH");
  Process run({BinPath("pe_run"), ArenaScenario(), "--seed", "8", "--lcm-url", url, "--log",
               TempDir() + "/episode.lcmlog"});
  ASSERT_TRUE(WaitUntil([&] { return LastTruthTick(truth) >= 20 || !run.Running(); }, 60s));
  ASSERT_TRUE(run.Running());
  run.Signal(SIGKILL);
  ASSERT_TRUE(run.Wait(5s).has_value());
  EXPECT_TRUE(LeftBehind(url, 10s).empty()) << Describe(EpisodeProcesses(url));
}

}  // namespace
}  // namespace pe::test
