#include "tools/pe_experiment/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pe::experiment {
namespace {

TEST(Stats, WilsonIntervalMatchesWorkedValues) {
  // 17 of 50 (the paper's scenario 1 pursuer wins): p = 0.34, 95 % Wilson [0.2244, 0.4785].
  const Interval i = WilsonInterval(17, 50);
  EXPECT_NEAR(i.value, 0.34, 1e-12);
  EXPECT_NEAR(i.low, 0.2244, 5e-4);
  EXPECT_NEAR(i.high, 0.4785, 5e-4);
  const Interval none = WilsonInterval(0, 10);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_GT(none.high, 0.2);  // zero successes still leaves room above
  EXPECT_EQ(WilsonInterval(0, 0).high, 1.0);
}

TEST(Stats, BootstrapIntervalHoldsTheMeanStaysInRangeAndRepeats) {
  const std::vector<double> xs = {1.0, 2.0, 2.5, 3.0, 10.0, 4.0, 3.5};
  const Interval a = MeanInterval(xs);
  EXPECT_NEAR(a.value, 26.0 / 7.0, 1e-12);
  EXPECT_LT(a.low, a.value);
  EXPECT_GT(a.high, a.value);
  EXPECT_GE(a.low, 1.0);
  EXPECT_LE(a.high, 10.0);
  const Interval b = MeanInterval(xs);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  const Interval one = MeanInterval({5.0});
  EXPECT_EQ(one.low, 5.0);
  EXPECT_EQ(one.high, 5.0);
}

}  // namespace
}  // namespace pe::experiment

namespace pe::experiment {
namespace {

TEST(Stats, McNemarExactMatchesWorkedValues) {
  // 0 vs 5 discordant pairs: 2 * (1/2)^5 = 0.0625.
  EXPECT_NEAR(McNemarExactP(0, 5), 0.0625, 1e-12);
  EXPECT_NEAR(McNemarExactP(5, 0), 0.0625, 1e-12);
  // 1 vs 9: 2 * (1 + 10) / 1024.
  EXPECT_NEAR(McNemarExactP(1, 9), 22.0 / 1024.0, 1e-12);
  // 3 vs 7: 2 * (1 + 10 + 45 + 120) / 1024.
  EXPECT_NEAR(McNemarExactP(3, 7), 352.0 / 1024.0, 1e-12);
  EXPECT_EQ(McNemarExactP(4, 4), 1.0);  // capped
  EXPECT_EQ(McNemarExactP(0, 0), 1.0);  // no discordant pair
  // Large counts stay finite: 0 vs 2000 is tiny but not NaN.
  EXPECT_GE(McNemarExactP(0, 2000), 0.0);
  EXPECT_LT(McNemarExactP(0, 2000), 1e-300 + 1e-12);
}

TEST(Stats, WilsonOfHalfAndMedian) {
  // 5 of 10: 95 % Wilson [0.2366, 0.7634].
  const Interval i = WilsonInterval(5, 10);
  EXPECT_NEAR(i.low, 0.2366, 1e-4);
  EXPECT_NEAR(i.high, 0.7634, 1e-4);
  EXPECT_DOUBLE_EQ(Median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4.0, 1.0, 2.0, 3.0}), 2.5);
  EXPECT_TRUE(std::isnan(Median({})));
}

}  // namespace
}  // namespace pe::experiment
