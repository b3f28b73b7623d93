// Bad input, table-driven: every command, given bad flags, numbers or files, prints a message
// naming what is wrong and exits with code 2, within a bounded time and without a crash report.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/reliability/rel_support.hpp"

namespace pe::test {
namespace {

using namespace std::chrono_literals;

// Files shared by the rows: "@X" in a row's arguments is replaced by the path of file X.
const std::map<std::string, std::string>& Files() {
  static const std::map<std::string, std::string> files = [] {
    const std::string dir = TempDir();
    std::map<std::string, std::string> f;
    const auto write = [&](const std::string& name, const std::string& text) {
      f[name] = dir + "/" + name;
      std::ofstream(f[name], std::ios::binary) << text;
    };
    write("garbage.yaml", "{{{ this: is [not yaml\n");
    write("empty.yaml", "");
    write("binary.yaml", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\xff\xff", 18));
    write("list.yaml", "- 1\n- 2\n");
    write("garbage.lcmlog", "this is not an lcm log at all");
    // The arena scenario with one field out of range.
    std::ifstream in(ArenaScenario());
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    text.replace(text.find("../arena.yaml"), 13, SourcePath("maps/arena.yaml"));
    text.replace(text.find("time_limit_s: 120"), 17, "time_limit_s: -5");
    write("badfield.yaml", text);
    // ... with a misspelt key, which must not silently leave the default in force.
    std::string typo = ss.str();
    typo.replace(typo.find("../arena.yaml"), 13, SourcePath("maps/arena.yaml"));
    typo.replace(typo.find("max_wheel_speed_mps:"), 20, "max_wheel_speed_mp:");
    write("typo.yaml", typo);
    // A map with a misspelt key, a map in map_server's raw mode, and scenarios that use them.
    const std::string map_head = "image: " + SourcePath("maps/arena.png") +
                                 "\nresolution: 0.0254\norigin: [0.0, 0.0, 0.0]\n";
    write("typomap.yaml", map_head + "ocupied_thresh: 0.6\n");
    write("rawmap.yaml", map_head + "mode: raw\n");
    for (const char* m : {"typomap", "rawmap"}) {
      std::string t = ss.str();
      t.replace(t.find("../arena.yaml"), 13, dir + "/" + m + ".yaml");
      write(std::string(m) + "_scenario.yaml", t);
    }
    write("typoagent.yaml",
          "robot: {id: E1, role: evader}\ngoal: {x_m: 1.0, y_m: 1.0}\n"
          "behaviour: {flee: true, evdae: false}\n");
    write("typoexperiment.yaml",
          "scenarios: [{name: a, file: " + ArenaScenario() + "}]\nepisods: 3\n");
    f["missing"] = dir + "/no_such_file.yaml";
    f["nodir"] = dir + "/no_such_dir/out";
    f["arena"] = ArenaScenario();
    return f;
  }();
  return files;
}

struct Row {
  std::string command;
  std::vector<std::string> args;
  std::string needle;  // must appear in stderr ("@X" = the path of file X)
};

std::string Expand(const std::string& s) {
  if (s.size() > 1 && s[0] == '@') return Files().at(s.substr(1));
  return s;
}

std::vector<Row> Rows() {
  return {
      // pe_sim
      {"pe_sim", {}, "scenario"},
      {"pe_sim", {"@missing"}, "@missing"},
      {"pe_sim", {"@garbage.yaml"}, "@garbage.yaml"},
      {"pe_sim", {"@empty.yaml"}, "@empty.yaml"},
      {"pe_sim", {"@binary.yaml"}, "@binary.yaml"},
      {"pe_sim", {"@list.yaml"}, "@list.yaml"},
      {"pe_sim", {"@badfield.yaml"}, "time_limit_s"},
      {"pe_sim",
       {"@typo.yaml"},
       "robots[0].max_wheel_speed_mp: unknown key (did you mean 'max_wheel_speed_mps'?)"},
      {"pe_sim", {"@typomap_scenario.yaml"}, "ocupied_thresh: unknown key (did you mean"},
      {"pe_sim", {"@rawmap_scenario.yaml"}, "mode: 'raw'"},
      {"pe_sim", {"@arena", "--frobnicate"}, "--frobnicate"},
      {"pe_sim", {"@arena", "--mode", "warp"}, "--mode"},
      {"pe_sim", {"@arena", "--speed", "fast"}, "--speed"},
      {"pe_sim", {"@arena", "--speed", "-3"}, "--speed"},
      {"pe_sim", {"@arena", "--seed", "1.5x"}, "--seed"},
      {"pe_sim", {"@arena", "--seed", "-3"}, "--seed"},  // refused, not wrapped to 2^64 - 3
      {"pe_sim", {"@arena", "--watchdog-s", "-1"}, "--watchdog-s"},
      {"pe_sim", {"@arena", "--test-drop-frames", "1.5"}, "--test-drop-frames"},
      {"pe_sim", {"@arena", "--truth-out", "@nodir"}, "--truth-out"},
      // pe_agent
      {"pe_agent", {}, "--role"},
      {"pe_agent", {"--role", "evader", "--id", "E1", "--config", "@missing"}, "@missing"},
      {"pe_agent",
       {"--role", "evader", "--id", "E1", "--config", "@garbage.yaml"},
       "@garbage.yaml"},
      {"pe_agent", {"--role", "evader", "--id", "E1", "--config", "@empty.yaml"}, "@empty.yaml"},
      {"pe_agent", {"--role", "evader", "--id", "E1", "--config", "@binary.yaml"}, "@binary.yaml"},
      {"pe_agent", {"--role", "wizard", "--id", "E1", "--config", "@arena"}, "wizard"},
      {"pe_agent",
       {"--role", "evader", "--id", "E1", "--config", "@typoagent.yaml"},
       "behaviour.evdae: unknown key (did you mean 'evade'?)"},
      {"pe_agent", {"--role", "evader", "--id", "E1", "--config", "@arena", "--bogus"}, "--bogus"},
      {"pe_agent", {"--print-settings-table", "chairs"}, "--print-settings-table"},
      // pe_run
      {"pe_run", {}, "scenario"},
      {"pe_run", {"@missing"}, "@missing"},
      {"pe_run", {"@garbage.yaml"}, "@garbage.yaml"},
      {"pe_run", {"@badfield.yaml"}, "time_limit_s"},
      {"pe_run", {"@typo.yaml"}, "max_wheel_speed_mp: unknown key"},
      {"pe_run", {"@arena", "--seed", "many"}, "--seed"},
      {"pe_run", {"@arena", "--seed", "-3"}, "--seed"},
      {"pe_run", {"@arena", "--mode", "warp"}, "--mode"},
      {"pe_run", {"@arena", "--timeout-s", "0"}, "--timeout-s"},
      {"pe_run", {"@arena", "--set", "novalue"}, "novalue"},
      {"pe_run", {"@arena", "--set", "planner.no_such_key=3"}, "no_such_key"},
      {"pe_run",
       {"@arena", "--set", "planner.populaton=3"},
       "planner.populaton: no such agent setting (did you mean 'planner.population'?)"},
      {"pe_run", {"@arena", "--pursuer-policy", "dance"}, "--pursuer-policy"},
      // pe_experiment
      {"pe_experiment", {"@missing"}, "@missing"},
      {"pe_experiment", {"@garbage.yaml"}, "@garbage.yaml"},
      {"pe_experiment", {"@list.yaml"}, "@list.yaml"},
      {"pe_experiment",
       {"@typoexperiment.yaml"},
       "episods: unknown key (did you mean 'episodes'?)"},
      {"pe_experiment", {"--jobs", "0"}, "--jobs"},
      {"pe_experiment", {"--episodes", "-2"}, "--episodes"},
      {"pe_experiment", {"--frobnicate"}, "--frobnicate"},
      // pe_bench_lockstep
      {"pe_bench_lockstep", {"@missing"}, "@missing"},
      {"pe_bench_lockstep", {"@arena", "--episodes", "0"}, "--episodes"},
      {"pe_bench_lockstep", {"@arena", "--first-seed", "x"}, "--first-seed"},
      {"pe_bench_lockstep", {"@arena", "--pursuer-policy", "fly"}, "--pursuer-policy"},
      {"pe_bench_lockstep", {"@arena", "--baseline-bin", "@missing"}, "--baseline-bin"},
      // pe_mapgen
      {"pe_mapgen", {}, "--out"},
      {"pe_mapgen", {"--out", "@nodir"}, "@nodir"},
      {"pe_mapgen", {"--out", "@nodir", "--kind", "maze"}, "--kind"},
      {"pe_mapgen", {"--out", "@nodir", "--seed", "x"}, "--seed"},
      {"pe_mapgen", {"--out", "@nodir", "--seed", "-1"}, "--seed"},
      // pe_relay
      {"pe_relay", {}, "--in"},
      {"pe_relay",
       {"--in", "udpm://239.255.76.67:7601?ttl=0", "--out", "udpm://239.255.76.67:7602?ttl=0",
        "--drop", "2"},
       "--drop"},
      {"pe_relay",
       {"--in", "udpm://239.255.76.67:7601?ttl=0", "--out", "udpm://239.255.76.67:7601?ttl=0"},
       "same URL"},
      {"pe_relay", {"--in", "nonsense://x", "--out", "udpm://239.255.76.67:7602?ttl=0"}, "--in"},
      // pe_soak
      {"pe_soak", {}, "episodes"},
      {"pe_soak", {"0"}, "episodes"},
      {"pe_soak", {"ten"}, "episodes"},
      {"pe_soak", {"1", "@missing"}, "@missing"},
      // pe_view
      {"pe_view", {"--log", "@missing", "--png", "@nodir"}, "@missing"},
      {"pe_view", {"--log", "@garbage.lcmlog", "--png", "/tmp/x.png"}, "@garbage.lcmlog"},
      {"pe_view", {"--fps", "zero"}, "--fps"},
      // pe_log
      {"pe_log", {"summary", "@missing"}, "@missing"},
      {"pe_log", {"summary", "@garbage.lcmlog"}, "@garbage.lcmlog"},
      {"pe_log", {"check", "@missing"}, "@missing"},
      {"pe_log", {"summary"}, "file"},
  };
}

class BadInput : public ::testing::TestWithParam<Row> {};

TEST_P(BadInput, ExitsTwoNamingTheCulprit) {
  const Row& row = GetParam();
  const std::string bin = BinPath(row.command);
  ASSERT_TRUE(std::filesystem::exists(bin)) << bin << " is not built";
  std::vector<std::string> argv = {bin};
  for (const std::string& a : row.args) argv.push_back(Expand(a));
  const RunResult r = pe::test::Run(argv, 30s);
  ASSERT_NE(r.exit_code, -999) << "hung: " << ::testing::PrintToString(argv);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const std::string needle = Expand(row.needle);
  EXPECT_NE(r.err.find(needle), std::string::npos) << "stderr does not name '" << needle << "':\n"
                                                   << r.err;
  for (const char* crash : {"terminate called", "Segmentation", "Aborted", "AddressSanitizer",
                            "runtime error:", "what():"}) {
    EXPECT_EQ(r.err.find(crash), std::string::npos) << r.err;
  }
}

std::string RowName(const ::testing::TestParamInfo<Row>& info) {
  std::string name = info.param.command + "_" + std::to_string(info.index);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(AllCommands, BadInput, ::testing::ValuesIn(Rows()), RowName);

// pe_run makes a temporary folder for configurations and process output; bad input (exit 2) must
// not leave it behind.
TEST(BadInputCleanUp, PeRunLeavesNoTemporaryFolderOnExitTwo) {
  const std::string tmp = TempDir() + "/tmp";
  std::filesystem::create_directories(tmp);
  for (const char* file : {"@typo.yaml", "@badfield.yaml", "@typomap_scenario.yaml"}) {
    const RunResult r =
        pe::test::Run({"/usr/bin/env", "TMPDIR=" + tmp, BinPath("pe_run"), Expand(file)}, 30s);
    EXPECT_EQ(r.exit_code, 2) << file << ": " << r.err;
    EXPECT_TRUE(std::filesystem::is_empty(tmp))
        << file << " left " << std::filesystem::directory_iterator(tmp)->path();
  }
}

}  // namespace
}  // namespace pe::test
