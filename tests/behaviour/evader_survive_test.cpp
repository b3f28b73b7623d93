// The paper evader under intent survive (pe_bench_chase): no goal; it hides from the start,
// flees at any sighting, hides again once sight is broken and never resumes a goal.
#include <gtest/gtest.h>

#include "agent/behaviour/evader.hpp"
#include "tests/behaviour/test_rooms.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;

Vec2 In(double x, double y) { return {x * kIn, y * kIn}; }

OccupancyGrid Room() {
  // 300 x 300 in, known, with a wall in the middle to hide behind.
  OccupancyGrid g = test_rooms::WalledRoom(300, 300, Cell::kFree);
  for (int y = 100; y < 200; ++y) g.Set(150, y, Cell::kOccupied);
  return g;
}

EvaderSettings Survive() {
  EvaderSettings s;
  s.survive = true;
  return s;
}

class SurviveTest : public ::testing::Test {
 protected:
  BehaviourOutput Step(double t, std::optional<Vec2> seen = std::nullopt) {
    const BehaviourInput in{t, pose_, belief_, seen, false, false, false};
    return evader_.Step(in);
  }

  OccupancyGrid belief_ = Room();
  Pose2 pose_{In(50, 50).x(), In(50, 50).y(), 0.0};
  Vec2 goal_ = In(50, 280);
  EvaderBehaviour evader_{goal_, Survive()};
};

TEST_F(SurviveTest, HidesFromTheStartInsteadOfGoingToTheGoal) {
  const BehaviourOutput out = Step(0.0);
  EXPECT_EQ(out.mode_name, "evade");
  ASSERT_TRUE(out.goal.has_value());
  ASSERT_TRUE(evader_.hiding_point().has_value());
  EXPECT_EQ(*out.goal, *evader_.hiding_point());
}

TEST_F(SurviveTest, FleesAtAnySightingEvenWhenTheGoalIsCloser) {
  Step(0.0);
  pose_ = {In(50, 270).x(), In(50, 270).y(), 0.0};  // 10 in from the goal
  const BehaviourOutput out = Step(0.05, In(150, 250));
  EXPECT_EQ(out.mode_name, "flee");
  EXPECT_TRUE(out.flee);
}

TEST_F(SurviveTest, NeverResumesTheGoal) {
  Step(0.0);
  Step(0.05, In(100, 50));
  EXPECT_EQ(Step(0.4).mode_name, "evade");
  for (double t = 1.0; t < 60.0; t += 1.0) ASSERT_EQ(Step(t).mode_name, "evade") << t;
}

TEST_F(SurviveTest, WithNowhereToHideItHolds) {
  // A room too tight for any seed: no hiding point, no goal.
  OccupancyGrid tight(20, 20, kIn, Vec2::Zero(), Cell::kOccupied);
  belief_ = tight;
  pose_ = {In(10, 10).x(), In(10, 10).y(), 0.0};
  const BehaviourOutput out = Step(0.0);
  EXPECT_EQ(out.mode_name, "evade");
  EXPECT_FALSE(out.goal.has_value());
}

TEST(EvaderIntentGoal, StillGoesToTheGoalByDefault) {
  const OccupancyGrid belief = Room();
  EvaderBehaviour e(In(50, 280));
  const BehaviourInput in{
      0.0, Pose2{In(50, 50).x(), In(50, 50).y(), 0.0}, belief, std::nullopt, false, false, false};
  const BehaviourOutput out = e.Step(in);
  EXPECT_EQ(out.mode_name, "go_to_goal");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_EQ(*out.goal, In(50, 280));
}

}  // namespace
}  // namespace pe::behaviour
