// Bad input to pe_log and pe_view: a message naming what is wrong, exit code 2.

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <pe/agent_telemetry_t.hpp>
#include <pe/belief_map_t.hpp>
#include <pe/episode_status_t.hpp>
#include <pe/motor_command_t.hpp>
#include <pe/provenance_t.hpp>
#include <pe/sensor_frame_t.hpp>
#include <pe/world_state_t.hpp>

#include <fstream>
#include <map>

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

template <typename Msg>
std::vector<std::uint8_t> Encode(Msg m) {
  m.nonce = 77;
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

// A finished episode with one message on every channel pe_sim and the agents publish, encoded
// with this build's messages; `flip_channel`'s type fingerprint is altered, as a log recorded by
// another version of that message has it.
std::string SmallEpisodeLog(const std::string& name, const std::string& flip_channel = "") {
  pe::provenance_t prov{};
  prov.git_commit = "abc1234";
  prov.clock_mode = "lockstep";
  pe::episode_status_t end{};
  end.state = pe::episode_status_t::EVADER_WON;
  end.outcome = "evader_won";
  end.utime = 50000;
  pe::motor_command_t motor{};
  motor.robot_id = "P1";
  pe::sensor_frame_t frame{};
  frame.robot_id = "P1";
  pe::agent_telemetry_t telemetry{};
  telemetry.robot_id = "P1";
  pe::belief_map_t belief{};
  belief.robot_id = "P1";
  const std::map<std::string, std::vector<std::uint8_t>> events = {
      {"PROVENANCE", Encode(prov)},
      {"TRUTH", Encode(pe::world_state_t{})},
      {"SENSORS_P1", Encode(frame)},
      {"MOTOR_P1", Encode(motor)},
      {"TELEMETRY_P1", Encode(telemetry)},
      {"BELIEF_P1", Encode(belief)},
      {"EPISODE", Encode(end)}};
  const std::string path = TempDir() + "/" + name;
  lcm::LogFile out(path, "w");
  for (const auto& [channel, bytes] : events) {
    std::vector<std::uint8_t> data = bytes;
    if (channel == flip_channel) data[7] ^= 0x01;  // the fingerprint's last byte
    lcm::LogEvent ev{};
    ev.channel = channel;
    ev.datalen = static_cast<std::int32_t>(data.size());
    ev.data = data.data();
    out.writeEvent(&ev);
  }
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

TEST(PeLogBadInput, LogOfAnotherMessageVersionExit2NamingChannelTypeAndCommit) {
  const RunResult ok =
      pe::test::Run({BinPath("pe_log"), "summary", SmallEpisodeLog("current.lcmlog")});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"undecodable\":0"), std::string::npos) << ok.out;
  for (const char* channel : {"BELIEF_P1", "SENSORS_P1", "TRUTH"}) {
    const std::string log = SmallEpisodeLog("other_" + std::string(channel) + ".lcmlog", channel);
    for (const char* command : {"summary", "check"}) {
      const RunResult r = pe::test::Run({BinPath("pe_log"), command, log});
      EXPECT_EQ(r.exit_code, 2) << channel << " " << command << ": " << r.out << r.err;
      for (const std::string& named : {log, std::string("another version of the messages"),
                                       "channel " + std::string(channel), std::string("abc1234")}) {
        EXPECT_NE(r.err.find(named), std::string::npos)
            << "does not name " << named << ": " << r.err;
      }
    }
  }
  const RunResult belief =
      pe::test::Run({BinPath("pe_log"), "summary", SmallEpisodeLog("b.lcmlog", "BELIEF_P1")});
  EXPECT_NE(belief.err.find("pe.belief_map_t"), std::string::npos) << belief.err;
  const RunResult view =
      pe::test::Run({BinPath("pe_view"), "--log", SmallEpisodeLog("v.lcmlog", "BELIEF_P1"), "--png",
                     TempDir() + "/v.png"});
  EXPECT_EQ(view.exit_code, 2) << view.err;
  EXPECT_NE(view.err.find("channel BELIEF_P1"), std::string::npos) << view.err;
  // PROVENANCE of another version too: the commit cannot be read, and the message says so.
  const RunResult prov =
      pe::test::Run({BinPath("pe_log"), "summary", SmallEpisodeLog("p.lcmlog", "PROVENANCE")});
  EXPECT_EQ(prov.exit_code, 2) << prov.err;
  EXPECT_NE(prov.err.find("channel PROVENANCE holds a pe.provenance_t"), std::string::npos)
      << prov.err;
  EXPECT_NE(prov.err.find("unknown commit"), std::string::npos) << prov.err;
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
