// EpisodeLog: channels, nonce filtering, final episode, time look-ups, and a written log read back.

#include "tools/pe_log/episode_log.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <vector>

#include "tests/support/process.hpp"

namespace pe::logs {
namespace {

template <typename Msg>
std::vector<std::uint8_t> Encode(const Msg& m) {
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

template <typename Msg>
void AddMsg(EpisodeLog& log, const std::string& channel, const Msg& m, bool follow = false) {
  const std::vector<std::uint8_t> buf = Encode(m);
  log.Add(channel, buf.data(), static_cast<int>(buf.size()), follow);
}

pe::world_state_t Truth(std::int64_t nonce, std::int64_t tick) {
  pe::world_state_t t;
  t.nonce = nonce;
  t.tick = tick;
  t.utime = (tick + 1) * 50000;
  t.num_robots = 0;
  return t;
}

pe::provenance_t Provenance(std::int64_t nonce) {
  pe::provenance_t p;
  p.nonce = nonce;
  p.clock_mode = "lockstep";
  return p;
}

TEST(ParseChannel, NamesTheKindAndTheRobot) {
  EXPECT_EQ(ParseChannel("TRUTH").kind, ChannelKind::kTruth);
  EXPECT_EQ(ParseChannel("MOTOR_P1").kind, ChannelKind::kMotor);
  EXPECT_EQ(ParseChannel("MOTOR_P1").robot_id, "P1");
  EXPECT_EQ(ParseChannel("BELIEF_E12").robot_id, "E12");
  EXPECT_EQ(ParseChannel("MOTOR_").kind, ChannelKind::kOther);
  EXPECT_EQ(ParseChannel("LCM_SELF_TEST").kind, ChannelKind::kOther);
}

TEST(EpisodeLog, KeepsOnlyTheLockedEpisodeAndCountsTheRest) {
  EpisodeLog log;
  log.LockNonce(7);
  AddMsg(log, "TRUTH", Truth(7, 0));
  AddMsg(log, "TRUTH", Truth(8, 1));  // another episode on the same port
  const std::uint8_t junk[3] = {1, 2, 3};
  log.Add("TRUTH", junk, 3);
  log.Add("SOMETHING_ELSE", junk, 3);
  EXPECT_EQ(log.truth().size(), 1u);
  EXPECT_EQ(log.counts().foreign, 1);
  EXPECT_EQ(log.counts().undecodable, 1);
  EXPECT_EQ(log.counts().other_channels, 1);
  EXPECT_EQ(log.counts().events, 4);
}

TEST(EpisodeLog, LiveViewerFollowsANewEpisode) {
  EpisodeLog log;
  AddMsg(log, "PROVENANCE", Provenance(1), true);
  AddMsg(log, "TRUTH", Truth(1, 0), true);
  AddMsg(log, "PROVENANCE", Provenance(2), true);
  AddMsg(log, "TRUTH", Truth(2, 0), true);
  ASSERT_TRUE(log.provenance());
  EXPECT_EQ(log.provenance()->nonce, 2);
  EXPECT_EQ(log.truth().size(), 1u);
  EXPECT_EQ(log.truth()[0].nonce, 2);
}

TEST(EpisodeLog, FinalEpisodeIsTheFirstThatIsNotRunning) {
  EpisodeLog log;
  pe::episode_status_t e;
  e.nonce = 1;
  e.state = pe::episode_status_t::RUNNING;
  e.utime = 1000000;
  AddMsg(log, "EPISODE", e);
  EXPECT_EQ(log.FinalEpisode(), nullptr);
  e.state = pe::episode_status_t::EVADER_WON;
  e.outcome = "evader_won";
  e.utime = 1500000;
  AddMsg(log, "EPISODE", e);
  AddMsg(log, "EPISODE", e);
  ASSERT_NE(log.FinalEpisode(), nullptr);
  EXPECT_EQ(log.FinalEpisode()->outcome, "evader_won");
  EXPECT_EQ(log.LastUtime(), 1500000);
}

TEST(LastAtOrBefore, FindsTheLatestMessageNotAfterTheTime) {
  std::vector<pe::world_state_t> list = {Truth(1, 0), Truth(1, 1), Truth(1, 2)};  // 50, 100, 150 ms
  EXPECT_EQ(LastAtOrBefore(list, 49999), nullptr);
  EXPECT_EQ(LastAtOrBefore(list, 50000)->tick, 0);
  EXPECT_EQ(LastAtOrBefore(list, 149999)->tick, 1);
  EXPECT_EQ(LastAtOrBefore(list, 10000000)->tick, 2);
}

TEST(ReadEpisodeLog, ReadsTheEpisodeOfTheFirstProvenanceInTimeOrder) {
  const std::string path = pe::test::TempDir() + "/small.lcmlog";
  {
    lcm::LogFile out(path, "w");
    ASSERT_TRUE(out.good());
    const auto write = [&](const std::string& channel, const std::vector<std::uint8_t>& buf) {
      lcm::LogEvent ev{};
      ev.timestamp = 0;
      ev.channel = channel;
      ev.datalen = static_cast<std::int32_t>(buf.size());
      ev.data = const_cast<std::uint8_t*>(buf.data());
      ASSERT_EQ(out.writeEvent(&ev), 0);
    };
    write("TRUTH", Encode(Truth(5, 1)));  // before the provenance, out of order
    write("TRUTH", Encode(Truth(5, 0)));
    write("TRUTH", Encode(Truth(6, 0)));
    write("PROVENANCE", Encode(Provenance(5)));
  }
  const EpisodeLog log = ReadEpisodeLog(path);
  ASSERT_EQ(log.truth().size(), 2u);
  EXPECT_EQ(log.truth()[0].tick, 0);
  EXPECT_EQ(log.truth()[1].tick, 1);
  EXPECT_EQ(log.counts().foreign, 1);
}

}  // namespace
}  // namespace pe::logs
