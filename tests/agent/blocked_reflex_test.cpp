#include "agent/reactive/blocked_reflex.hpp"

#include <gtest/gtest.h>

namespace pe::agent {
namespace {

constexpr double kTickS = 0.05;

TEST(BlockedReflex, ARobotHeldInPlaceTriesTheOppositeMotionThenHandsBack) {
  BlockedReflex reflex;
  const WheelSpeeds spin_left{-0.5, 0.5};
  const Pose2 held{2.0, 2.0, 0.3};
  WheelSpeeds out;
  int k = 0;
  // Commanded to spin, the pose does not change: after a few ticks the reflex acts.
  for (; k < 10 && !reflex.active(); ++k) out = reflex.Step(k * kTickS, held, spin_left);
  ASSERT_TRUE(reflex.active());
  EXPECT_LE(k, 5);
  EXPECT_EQ(out, (WheelSpeeds{0.5, -0.5}));  // the opposite spin first
  // Still held: it moves on to another motion.
  for (int i = 0; i < 4; ++i, ++k) out = reflex.Step(k * kTickS, held, spin_left);
  EXPECT_TRUE(reflex.active());
  EXPECT_FALSE(out == (WheelSpeeds{0.5, -0.5}));
  // That one moves the robot clear (3 in): the wanted command comes back.
  out = reflex.Step(k * kTickS, {2.0 - 3 * kMetresPerInch, 2.0, 0.3}, spin_left);
  EXPECT_FALSE(reflex.active());
  EXPECT_EQ(out, spin_left);
}

TEST(BlockedReflex, AMovingOrStoppedRobotIsLeftAlone) {
  BlockedReflex reflex;
  const WheelSpeeds ahead{0.8, 0.8};
  for (int k = 0; k < 40; ++k) {
    const Pose2 pose{1.0 + 0.03 * k, 1.0, 0.0};
    EXPECT_EQ(reflex.Step(k * kTickS, pose, ahead), ahead);
  }
  BlockedReflex parked;
  for (int k = 0; k < 40; ++k) EXPECT_EQ(parked.Step(k * kTickS, {1, 1, 0}, {}), WheelSpeeds{});
  EXPECT_FALSE(parked.active());
}

}  // namespace
}  // namespace pe::agent
