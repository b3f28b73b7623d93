// pe_relay's fault model: the rates it is given are the rates it applies, a held message comes
// out after the next one, nothing is lost or invented at zero rates, and a seed repeats a run.

#include <gtest/gtest.h>

#include "tools/pe_relay/echo_filter.hpp"
#include "tools/pe_relay/lossy_link.hpp"

namespace pe::relay {
namespace {

std::vector<std::string> PushAll(LossyLink& link, int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) {
    for (const Message& m : link.Push({"C", std::to_string(i)})) out.push_back(m.payload);
  }
  if (auto m = link.Flush()) out.push_back(m->payload);
  return out;
}

TEST(LossyLink, ZeroRatesPassEverythingInOrder) {
  LossyLink link({}, 1);
  const auto out = PushAll(link, 100);
  ASSERT_EQ(out.size(), 100u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(out[i], std::to_string(i));
  EXPECT_EQ(link.counters().forwarded, 100);
}

TEST(LossyLink, RatesAreApplied) {
  LossyLink link({0.10, 0.05, 0.10}, 7);
  const int n = 20000;
  const auto out = PushAll(link, n);
  const LinkCounters& c = link.counters();
  EXPECT_EQ(c.received, n);
  EXPECT_NEAR(c.dropped / double(n), 0.10, 0.01);
  EXPECT_NEAR(c.duplicated / double(n), 0.05 * 0.9, 0.01);
  EXPECT_GT(c.reordered, n / 20);
  EXPECT_EQ(static_cast<std::int64_t>(out.size()), c.forwarded);
  EXPECT_EQ(c.forwarded, n - c.dropped + c.duplicated);
}

TEST(LossyLink, AHeldMessageComesOutAfterTheNextOne) {
  LossyLink link({0.0, 0.0, 1.0}, 3);
  EXPECT_TRUE(link.Push({"C", "a"}).empty());  // held
  const auto out = link.Push({"C", "b"});      // b passes, then a
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].payload, "b");
  EXPECT_EQ(out[1].payload, "a");
  EXPECT_TRUE(link.Push({"C", "c"}).empty());
  ASSERT_TRUE(link.Flush().has_value());  // nothing follows: the caller flushes it
  EXPECT_FALSE(link.holding());
}

TEST(LossyLink, TheSameSeedRepeatsTheRunAndAnotherDoesNot) {
  LossyLink a({0.2, 0.2, 0.2}, 11), b({0.2, 0.2, 0.2}, 11), c({0.2, 0.2, 0.2}, 12);
  const auto ra = PushAll(a, 500), rb = PushAll(b, 500), rc = PushAll(c, 500);
  EXPECT_EQ(ra, rb);
  EXPECT_NE(ra, rc);
}

TEST(EchoFilter, SwallowsOneCopyPerPublication) {
  EchoFilter f;
  f.Published("SENSORS_E1", "abc");
  f.Published("SENSORS_E1", "abc");
  EXPECT_FALSE(f.IsEcho("SENSORS_P1", "abc"));  // another channel: not ours
  EXPECT_TRUE(f.IsEcho("SENSORS_E1", "abc"));
  EXPECT_TRUE(f.IsEcho("SENSORS_E1", "abc"));
  EXPECT_FALSE(f.IsEcho("SENSORS_E1", "abc"));  // a third copy is someone else's
  EXPECT_EQ(f.pending(), 0u);
}

}  // namespace
}  // namespace pe::relay
