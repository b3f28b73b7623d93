// The direct baseline evader: runs straight away from the last sighting while it sees the
// pursuer and for run_after_s after, then heads for its goal, or holds without one.
#include <gtest/gtest.h>

#include "agent/behaviour/direct_evader.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;

Vec2 In(double x, double y) { return {x * kIn, y * kIn}; }

class DirectEvaderTest : public ::testing::Test {
 protected:
  BehaviourOutput Step(DirectEvaderBehaviour& e, double t, std::optional<Vec2> seen = std::nullopt,
                       bool stuck = false) {
    const BehaviourInput in{t, pose_, belief_, seen, stuck, false, false};
    return e.Step(in);
  }

  OccupancyGrid belief_{600, 600, kIn, Vec2::Zero(), Cell::kUnknown};
  Pose2 pose_{In(300, 300).x(), In(300, 300).y(), 0.0};
  Vec2 goal_ = In(60, 540);
};

TEST_F(DirectEvaderTest, GoesToItsGoalUntilItSeesThePursuer) {
  DirectEvaderBehaviour e(goal_);
  const BehaviourOutput out = Step(e, 0.0);
  EXPECT_EQ(out.mode_name, "go_to_goal");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_EQ(*out.goal, goal_);
  EXPECT_FALSE(out.flee);
}

TEST_F(DirectEvaderTest, RunsStraightAwayFromTheSightingThenBackToTheGoal) {
  DirectEvaderBehaviour e(goal_);
  Step(e, 0.0);
  BehaviourOutput out = Step(e, 1.0, In(200, 300));  // pursuer 100 in to the west
  EXPECT_EQ(out.mode_name, "run_away");
  EXPECT_FALSE(out.flee);
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_NEAR(out.goal->y(), In(0, 300).y(), 1e-9);  // due east
  EXPECT_NEAR(out.goal->x(), In(540, 0).x(), 1e-9);  // 240 in ahead
  // Out of sight: still running for 3 s, then the goal again.
  EXPECT_EQ(Step(e, 3.9).mode_name, "run_away");
  out = Step(e, 4.1);
  EXPECT_EQ(out.mode_name, "go_to_goal");
  EXPECT_EQ(*out.goal, goal_);
}

TEST_F(DirectEvaderTest, TheAwayGoalStaysInsideTheMap) {
  DirectEvaderBehaviour e(goal_, DirectEvaderSettings{.world_max = In(600, 600)});
  pose_ = {In(500, 300).x(), In(500, 300).y(), 0.0};
  const BehaviourOutput out = Step(e, 0.0, In(400, 300));
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_NEAR(out.goal->x(), In(600, 0).x() - DirectEvaderSettings{}.margin_m, 1e-9);
  EXPECT_NEAR(out.goal->y(), In(0, 300).y(), 1e-9);
}

TEST_F(DirectEvaderTest, WithoutAGoalItHolds) {
  DirectEvaderBehaviour e(std::nullopt);
  EXPECT_FALSE(Step(e, 0.0).goal.has_value());
  EXPECT_TRUE(Step(e, 1.0, In(200, 300)).goal.has_value());
  EXPECT_FALSE(Step(e, 5.0).goal.has_value());
}

TEST_F(DirectEvaderTest, StuckWalksAtRandomThenReturns) {
  DirectEvaderBehaviour e(goal_);
  Step(e, 0.0);
  BehaviourOutput out = Step(e, 1.0, std::nullopt, true);
  EXPECT_EQ(out.mode_name, "random_walk");
  EXPECT_TRUE(out.random_walk);
  out = Step(e, 1.0 + DirectEvaderSettings{}.random_walk_s + 0.05);
  EXPECT_EQ(out.mode_name, "go_to_goal");
}

}  // namespace
}  // namespace pe::behaviour
