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

TEST(StallMeter, TurningRoundWhereItStandsIsToldApartFromBeingHeld) {
  // Drive east at top speed for 2 s, turn round on the spot in 0.6 s, drive back west for 2 s.
  StallMeter turn(1.0);
  double x = 0.0, theta = 0.0;
  for (int k = 0; k <= 92; ++k) {
    const double t = k * kTickS;
    if (k > 0 && t <= 2.0 + 1e-9) x += kTickS;
    if (t > 2.0 + 1e-9 && t <= 2.6 + 1e-9) theta = WrapAngle(theta + kPi * kTickS / 0.6);
    if (t > 2.6 + 1e-9) x -= kTickS;
    turn.Add(t, Pose2{x, 0.0, theta});
  }
  // About 1.2 s stalled (the windows whose travel out and back nearly cancel), most of it by
  // windows that turned the robot round.
  EXPECT_GT(turn.stalled_s(), 1.0);
  EXPECT_LT(turn.stalled_s(), 1.4);
  EXPECT_GT(turn.stalled_turning_s(), 0.8 * turn.stalled_s());
  EXPECT_LE(turn.stalled_turning_s(), turn.stalled_s());
  // Held still for the same time, heading unchanged: stalled, none of it turning round.
  StallMeter held(1.0);
  for (int k = 0; k <= 92; ++k) held.Add(k * kTickS, Pose2{1.0, 1.0, 0.3});
  EXPECT_GT(held.stalled_s(), 3.0);
  EXPECT_DOUBLE_EQ(held.stalled_turning_s(), 0.0);
  // Fed positions only, nothing is put down to turning.
  StallMeter positions(1.0);
  for (int k = 0; k <= 40; ++k) positions.Add(k * kTickS, Vec2(1.0, 1.0));
  EXPECT_DOUBLE_EQ(positions.stalled_turning_s(), 0.0);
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
