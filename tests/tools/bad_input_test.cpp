// Bad input to pe_log and pe_view: a message naming what is wrong, exit code 2.

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <fstream>

#include "tests/support/process.hpp"

namespace pe::test {
namespace {

std::string GarbageFile() {
  const std::string path = TempDir() + "/garbage.lcmlog";
  std::ofstream(path) << "this is not an LCM log file, just some text\n";
  return path;
}

// A valid LCM log with no PROVENANCE: not a log of a pe_sim episode.
std::string LogWithoutProvenance() {
  const std::string path = TempDir() + "/noprov.lcmlog";
  lcm::LogFile out(path, "w");
  std::uint8_t data[4] = {0, 1, 2, 3};
  lcm::LogEvent ev{};
  ev.channel = "TRUTH";
  ev.datalen = 4;
  ev.data = data;
  out.writeEvent(&ev);
  return path;
}

void ExpectBadInput(const std::vector<std::string>& argv, const std::string& named) {
  const RunResult r = Run(argv);
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(named), std::string::npos)
      << "stderr does not name '" << named << "': " << r.err;
}

TEST(PeLogBadInput, MissingCorruptOrForeignLogsExit2NamingTheFile) {
  ExpectBadInput({BinPath("pe_log"), "summary", "/nonexistent/x.lcmlog"}, "/nonexistent/x.lcmlog");
  const std::string garbage = GarbageFile();
  ExpectBadInput({BinPath("pe_log"), "summary", garbage}, garbage);
  ExpectBadInput({BinPath("pe_log"), "check", garbage}, garbage);
  const std::string noprov = LogWithoutProvenance();
  ExpectBadInput({BinPath("pe_log"), "check", noprov}, "PROVENANCE");
}

TEST(PeLogBadInput, BadFlagsExit2) {
  ExpectBadInput({BinPath("pe_log")}, "subcommand");
  ExpectBadInput({BinPath("pe_log"), "summary"}, "file");
  ExpectBadInput({BinPath("pe_log"), "check", "x.lcmlog", "--bogus"}, "--bogus");
}

TEST(PeViewBadInput, NoOutputMissingLogOrBadFlagsExit2) {
  ExpectBadInput({BinPath("pe_view"), "--log", "/nonexistent/x.lcmlog"}, "output");
  ExpectBadInput({BinPath("pe_view"), "--log", "/nonexistent/x.lcmlog", "--png", "/tmp/x.png"},
                 "/nonexistent/x.lcmlog");
  const std::string garbage = GarbageFile();
  ExpectBadInput({BinPath("pe_view"), "--log", garbage, "--png", TempDir() + "/x.png"}, garbage);
  ExpectBadInput({BinPath("pe_view"), "--log", garbage, "--png", "x.png", "--fps", "0"}, "--fps");
  ExpectBadInput({BinPath("pe_view"), "--log", garbage, "--lcm-url", "udpm://", "--png", "x.png"},
                 "excludes");
}

}  // namespace
}  // namespace pe::test
