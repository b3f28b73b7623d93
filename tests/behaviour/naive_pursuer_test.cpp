// The naive baseline pursuer: explore by Algorithm 3, chase the sighting itself (no prediction),
// then the last sighting (no smart seeding), then explore again; random walk when stuck.
#include <gtest/gtest.h>

#include "agent/behaviour/naive_pursuer.hpp"
#include "tests/behaviour/test_rooms.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;
constexpr double kTick = 0.05;  // 20 Hz

using test_rooms::WalledRoom;

Vec2 In(double x, double y) { return {x * kIn, y * kIn}; }

class NaivePursuerTest : public ::testing::Test {
 protected:
  BehaviourOutput Step(double t, std::optional<Vec2> seen = std::nullopt, bool stuck = false,
                       bool reached = false, bool unreachable = false) {
    const BehaviourInput in{t, pose_, belief_, seen, stuck, reached, unreachable};
    return pursuer_.Step(in);
  }

  OccupancyGrid belief_ = WalledRoom(300, 300, Cell::kUnknown);
  Pose2 pose_{In(30, 30).x(), In(30, 30).y(), 0.0};
  NaivePursuerBehaviour pursuer_;
};

TEST_F(NaivePursuerTest, ExploresByMaxVisibilityBeforeSeeingTheEvader) {
  const BehaviourOutput out = Step(0.0);
  EXPECT_EQ(out.mode_name, "explore");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_TRUE(belief_.ContainsWorld(*out.goal));
  EXPECT_FALSE(out.random_walk);
  EXPECT_FALSE(out.flee);
  EXPECT_FALSE(out.prediction.has_value());
}

TEST_F(NaivePursuerTest, ChasesTheEvaderWhereItIsEveryTickWithoutPrediction) {
  Step(0.0);
  for (int i = 0; i <= 20; ++i) {
    const Vec2 evader = In(100 + 30 * i * kTick, 130);
    const BehaviourOutput out = Step(1.0 + i * kTick, evader);
    EXPECT_EQ(out.mode_name, "pursue");
    ASSERT_TRUE(out.goal.has_value());
    EXPECT_EQ(*out.goal, evader);  // the sighting itself, not a point ahead of it
    EXPECT_FALSE(out.prediction.has_value());
  }
}

TEST_F(NaivePursuerTest, SightLostGoesToTheLastSightingThenExplores) {
  Step(0.0);
  double t = 1.0;
  Vec2 last = Vec2::Zero();
  for (int i = 0; i <= 20; ++i, t += kTick) {
    last = In(100 + 30 * i * kTick, 150);
    Step(t, last);
  }
  EXPECT_EQ(Step(t).mode_name, "pursue");  // one frame without a hit is not a loss yet
  t += 0.3;
  BehaviourOutput out = Step(t);
  EXPECT_EQ(out.mode_name, "last_sighting");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_EQ(*out.goal, last);
  // Still on the way: it keeps the last sighting, however long it takes.
  t += 20.0;
  EXPECT_EQ(Step(t).mode_name, "last_sighting");
  // Arrived: explore, with a seed of Algorithm 3.
  pose_ = {last.x(), last.y(), 0.0};
  t += 1.0;
  out = Step(t);
  EXPECT_EQ(out.mode_name, "explore");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_NE(*out.goal, last);
}

TEST_F(NaivePursuerTest, UnreachableLastSightingIsGivenUp) {
  Step(0.0);
  Step(1.0, In(200, 200));
  EXPECT_EQ(Step(1.5).mode_name, "last_sighting");
  EXPECT_EQ(Step(2.0, std::nullopt, false, false, true).mode_name, "explore");
}

TEST_F(NaivePursuerTest, StuckWalksAtRandomForAWhileThenExplores) {
  Step(0.0);
  BehaviourOutput out = Step(1.0, std::nullopt, true);
  EXPECT_EQ(out.mode_name, "random_walk");
  EXPECT_TRUE(out.random_walk);
  EXPECT_EQ(Step(1.0 + NaivePursuerSettings{}.random_walk_s / 2).mode_name, "random_walk");
  out = Step(1.0 + NaivePursuerSettings{}.random_walk_s + kTick);
  EXPECT_EQ(out.mode_name, "explore");
  EXPECT_FALSE(out.random_walk);
}

TEST_F(NaivePursuerTest, SameSeedSameChoices) {
  NaivePursuerBehaviour other;
  for (int i = 0; i < 10; ++i) {
    const double t = i * 0.5;
    const BehaviourInput in{t, pose_, belief_, std::nullopt, false, false, false};
    const BehaviourOutput a = pursuer_.Step(in);
    const BehaviourOutput b = other.Step(in);
    ASSERT_TRUE(a.goal && b.goal);
    EXPECT_EQ(*a.goal, *b.goal);
  }
}

TEST_F(NaivePursuerTest, AccountsTimePerMode) {
  Step(0.0);
  Step(1.0, In(100, 100));
  Step(2.0, In(100, 100));
  const std::vector<double>& s = pursuer_.ModeSeconds();
  ASSERT_EQ(s.size(), NaivePursuerBehaviour::kModeNames.size());
  EXPECT_NEAR(s[static_cast<int>(NaivePursuerMode::kExplore)], 1.0, 1e-9);
  EXPECT_NEAR(s[static_cast<int>(NaivePursuerMode::kPursue)], 1.0, 1e-9);
}

}  // namespace
}  // namespace pe::behaviour
