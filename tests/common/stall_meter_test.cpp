#include "common/stall_meter.hpp"

#include <gtest/gtest.h>

namespace pe {
namespace {

constexpr double kTickS = 0.05;

TEST(StallMeter, ARobotDrivingAtHalfSpeedNeverStalls) {
  StallMeter m(1.0);
  for (int k = 0; k <= 200; ++k) m.Add(k * kTickS, Vec2(0.5 * k * kTickS, 0.0));
  EXPECT_DOUBLE_EQ(m.stalled_s(), 0.0);
  EXPECT_NEAR(m.observed_s(), 10.0, 1e-9);
}

TEST(StallMeter, StandingStillCountsTheWholeTimeOnceAWindowHasPassed) {
  StallMeter m(1.0);
  for (int k = 0; k <= 100; ++k) m.Add(k * kTickS, Vec2(1.0, 2.0));
  // The union of the stalled windows covers all of [0, 5].
  EXPECT_NEAR(m.stalled_s(), 5.0, 1e-9);
}

TEST(StallMeter, TurningInPlaceOrCreepingBelowAFifthOfTopSpeedIsAStall) {
  StallMeter m(1.0);
  // 0.15 m/s: 0.15 m per 1 s window, under 0.2 x 1 m/s x 1 s.
  for (int k = 0; k <= 100; ++k) m.Add(k * kTickS, Vec2(0.15 * k * kTickS, 0.0));
  EXPECT_NEAR(m.stalled_s(), 5.0, 1e-9);
  StallMeter fast(1.0);
  for (int k = 0; k <= 100; ++k) fast.Add(k * kTickS, Vec2(0.25 * k * kTickS, 0.0));
  EXPECT_DOUBLE_EQ(fast.stalled_s(), 0.0);
}

TEST(StallMeter, AShortStopInsideMotionCountsTheWindowsThatSeeIt) {
  StallMeter m(1.0);
  double x = 0.0;
  // Drive 2 s, stop 2 s, drive 2 s.
  for (int k = 0; k <= 120; ++k) {
    const double t = k * kTickS;
    if (t <= 2.0 || t > 4.0) x += (k == 0 ? 0.0 : 1.0 * kTickS);
    m.Add(t, Vec2(x, 0.0));
  }
  // Windows ending in (2.2, 4.2) or so have moved under 0.2 m: about 2 s of stalled time.
  EXPECT_GT(m.stalled_s(), 1.5);
  EXPECT_LT(m.stalled_s(), 2.5);
}

TEST(StallMeter, ADeclaredHoldIsNotAStall) {
  StallMeter m(1.0);
  for (int k = 0; k <= 100; ++k) m.Add(k * kTickS, Vec2(3.0, 3.0), /*holding=*/true);
  EXPECT_DOUBLE_EQ(m.stalled_s(), 0.0);
  // After the hold ends (5 s), standing still counts again: every window that starts after it,
  // so [5.05, 10] once the first such window [5.05, 6.05] has passed.
  for (int k = 101; k <= 200; ++k) m.Add(k * kTickS, Vec2(3.0, 3.0));
  EXPECT_NEAR(m.stalled_s(), 4.95, 1e-9);
}

}  // namespace
}  // namespace pe
