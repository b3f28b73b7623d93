// The pursuer's mode state machine: explore, pursue on sight, smart seeding when sight is lost,
// explore again after reaching the smart seed, random walk when stuck, rate-limited re-choosing.
#include <gtest/gtest.h>

#include "agent/behaviour/pursuer.hpp"
#include "tests/behaviour/test_rooms.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;
constexpr double kTick = 0.05;  // 20 Hz

OccupancyGrid Room(int w, int h, Cell fill) { return test_rooms::WalledRoom(w, h, fill); }

Vec2 In(double x, double y) { return {x * kIn, y * kIn}; }

class PursuerTest : public ::testing::Test {
 protected:
  BehaviourOutput Step(double t, std::optional<Vec2> seen = std::nullopt, bool stuck = false,
                       bool unreachable = false) {
    const BehaviourInput in{t, pose_, belief_, seen, stuck, false, unreachable};
    return pursuer_.Step(in);
  }

  OccupancyGrid belief_ = Room(300, 300, Cell::kUnknown);
  Pose2 pose_{In(30, 30).x(), In(30, 30).y(), 0.0};
  PursuerBehaviour pursuer_;
};

TEST_F(PursuerTest, ExploresByMaxVisibilityBeforeSeeingTheEvader) {
  const BehaviourOutput out = Step(0.0);
  EXPECT_EQ(out.mode_name, "explore");
  EXPECT_EQ(pursuer_.mode(), PursuerMode::kExplore);
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_TRUE(belief_.ContainsWorld(*out.goal));
  EXPECT_FALSE(out.random_walk);
  EXPECT_FALSE(out.flee);
  EXPECT_FALSE(out.prediction.has_value());
}

// A room it has seen all of: each time the pursuer arrives at its seed it hops on at least 1.5 m
// (explore_min_hop_m). It chose seeds a few inches off round the middle, the most visible place,
// for ever, and never looked round the corners.
TEST_F(PursuerTest, ExploringAKnownRoomItHopsOnRatherThanStaysInTheMiddle) {
  belief_ = Room(300, 300, Cell::kFree);
  double t = 0.0;
  pose_ = {In(150, 150).x(), In(150, 150).y(), 0.0};
  BehaviourOutput out = Step(t);
  for (int hop = 0; hop < 8; ++hop) {
    ASSERT_TRUE(out.goal.has_value());
    const Vec2 arrived = *out.goal;
    pose_ = {arrived.x(), arrived.y(), 0.0};
    t += 1.0;
    out = Step(t);
    ASSERT_TRUE(out.goal.has_value());
    EXPECT_GE((*out.goal - arrived).norm(), 1.5) << "hop " << hop;
  }
}

TEST_F(PursuerTest, SightGainedPursuesThePredictedPoint) {
  Step(0.0);
  // The evader runs along +x at 30 in/s, 100 in from the pursuer.
  BehaviourOutput out;
  for (int i = 0; i <= 20; ++i) {
    out = Step(1.0 + i * kTick, In(100 + 30 * i * kTick, 130));
  }
  EXPECT_EQ(out.mode_name, "pursue");
  ASSERT_TRUE(out.prediction.has_value());
  EXPECT_EQ(out.prediction->pattern, MotionPattern::kLine);
  ASSERT_TRUE(out.goal.has_value());
  // Ahead of the last sighting (130, 130) along +x.
  EXPECT_GT(out.goal->x(), In(135, 0).x());
  EXPECT_NEAR(out.goal->y(), In(0, 130).y(), 2 * kIn);
}

TEST_F(PursuerTest, SightLostStartsSmartSeedingAroundTheLastSighting) {
  Step(0.0);
  double t = 1.0;
  for (int i = 0; i <= 20; ++i, t += kTick) Step(t, In(100 + 30 * i * kTick, 150));
  const Vec2 last = pursuer_.track().last().position;
  // One frame without a hit is not a loss yet.
  EXPECT_EQ(Step(t).mode_name, "pursue");
  t += 0.3;
  const BehaviourOutput out = Step(t);
  EXPECT_EQ(out.mode_name, "smart_seeding");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_LE((*out.goal - last).norm(), PursuerSettings{}.smart.radius_m + 1e-9);
}

TEST_F(PursuerTest, ReachingTheSmartSeedWithoutSightGoesBackToExploring) {
  Step(0.0);
  double t = 1.0;
  for (int i = 0; i <= 20; ++i, t += kTick) Step(t, In(100 + 30 * i * kTick, 150));
  t += 0.5;
  BehaviourOutput out = Step(t);
  ASSERT_EQ(out.mode_name, "smart_seeding");
  ASSERT_TRUE(out.goal.has_value());
  pose_.x = out.goal->x();  // arrived
  pose_.y = out.goal->y();
  out = Step(t + kTick);
  EXPECT_EQ(out.mode_name, "explore");
}

TEST_F(PursuerTest, StuckWalksAtRandomForABoundedTimeThenCarriesOn) {
  Step(0.0);
  BehaviourOutput out = Step(0.1, std::nullopt, /*stuck=*/true);
  EXPECT_EQ(out.mode_name, "random_walk");
  EXPECT_TRUE(out.random_walk);
  // Still walking before random_walk_s (3 s) is over, even with the stuck flag gone.
  out = Step(2.5);
  EXPECT_EQ(out.mode_name, "random_walk");
  out = Step(3.2);
  EXPECT_EQ(out.mode_name, "explore");
  EXPECT_FALSE(out.random_walk);
}

TEST_F(PursuerTest, StuckWhilePursuingReturnsToTheSearchForTheEvader) {
  double t = 0.0;
  for (int i = 0; i <= 10; ++i, t += kTick) Step(t, In(100 + 30 * i * kTick, 150));
  EXPECT_EQ(Step(t, std::nullopt, true).mode_name, "random_walk");
  EXPECT_EQ(Step(t + 3.5).mode_name, "smart_seeding");
}

TEST_F(PursuerTest, ReChoosesAtMostTwiceASecond) {
  // The planner reports every goal unreachable: the pursuer re-chooses, but at most at 2 Hz.
  for (int i = 0; i <= 40; ++i) Step(i * kTick, std::nullopt, false, /*unreachable=*/true);
  EXPECT_EQ(pursuer_.choices(), 5);  // t = 0, 0.5, 1.0, 1.5, 2.0
}

TEST_F(PursuerTest, ArrivingAtTheExploreSeedChoosesANewOne) {
  const Vec2 first = *Step(0.0).goal;
  pose_.x = first.x();
  pose_.y = first.y();
  const BehaviourOutput out = Step(1.0);
  EXPECT_EQ(pursuer_.choices(), 2);
  EXPECT_EQ(out.mode_name, "explore");
}

TEST_F(PursuerTest, NewObstaclesAroundTheSeedMakeItChooseAgain) {
  const Vec2 first = *Step(0.0).goal;
  Step(0.5);
  EXPECT_EQ(pursuer_.choices(), 1);  // nothing changed, nothing re-chosen
  // Box the seed in on three sides: its visibility collapses.
  const CellIndex c = belief_.WorldToCell(first);
  for (int k = -20; k <= 20; ++k) {
    for (const auto& [x, y] : {std::pair{c.x + k, c.y + 20}, std::pair{c.x + k, c.y - 20},
                               std::pair{c.x - 20, c.y + k}}) {
      if (belief_.InBounds(x, y)) belief_.Set(x, y, Cell::kOccupied);
    }
  }
  Step(1.0);
  EXPECT_EQ(pursuer_.choices(), 2);
}

TEST_F(PursuerTest, AccountsTheTimeInEachMode) {
  double t = 0.0;
  for (; t < 1.0 - 1e-9; t += kTick) Step(t);                                // explore
  for (int i = 0; i < 20; ++i, t += kTick) Step(t, In(100 + 1.5 * i, 150));  // pursue
  Step(t);
  const auto& s = pursuer_.ModeSeconds();
  ASSERT_EQ(s.size(), pursuer_.ModeNames().size());
  EXPECT_NEAR(s[0], 1.0, 1e-6);
  EXPECT_NEAR(s[2], 1.0, 1e-6);
  EXPECT_NEAR(s[0] + s[1] + s[2] + s[3], t, 1e-6);
}

TEST(CandidateCacheTest, RecomputesOnlyWhenTheMapChangesOrTheRobotLeavesTheReachableSet) {
  // Two rooms joined by a door; the robot walks about the left one.
  OccupancyGrid g = Room(300, 150, Cell::kFree);
  for (int y = 0; y < 150; ++y) {
    if (y < 60 || y > 90) g.Set(150, y, Cell::kOccupied);
  }
  const SeedSettings s;
  FieldCache fields(FieldCache::NearClearanceFor(s));
  fields.Update(g);
  CandidateCache cache;
  const SeedCandidates& first = cache.Update(fields.field(), In(40, 40), s);
  EXPECT_TRUE(first.Contains(In(250, 75)));
  cache.Update(fields.field(), In(60, 90), s);  // moved, same map: reused
  EXPECT_EQ(cache.recomputed(), 1);
  // The door closes: the field changes in place and the candidates follow.
  for (int y = 60; y <= 90; ++y) g.Set(150, y, Cell::kOccupied);
  EXPECT_TRUE(fields.Update(g));
  const SeedCandidates& closed = cache.Update(fields.field(), In(60, 90), s);
  EXPECT_EQ(cache.recomputed(), 2);
  EXPECT_FALSE(closed.Contains(In(250, 75)));
  EXPECT_TRUE(closed.Contains(In(75, 75)));
  // Standing in the other (now separate) room: a fresh fill from there.
  const SeedCandidates& right = cache.Update(fields.field(), In(250, 75), s);
  EXPECT_EQ(cache.recomputed(), 3);
  EXPECT_TRUE(right.Contains(In(250, 75)));
  EXPECT_FALSE(right.Contains(In(75, 75)));
}

TEST_F(PursuerTest, SameSeedSameInputsSameGoals) {
  PursuerBehaviour other;
  for (int i = 0; i < 30; ++i) {
    const BehaviourInput in{i * 0.1, pose_, belief_, std::nullopt, false, false, i % 7 == 0};
    const BehaviourOutput a = pursuer_.Step(in);
    const BehaviourOutput b = other.Step(in);
    ASSERT_EQ(a.goal.has_value(), b.goal.has_value());
    if (a.goal) {
      EXPECT_EQ(*a.goal, *b.goal);
    }
  }
}

}  // namespace
}  // namespace pe::behaviour
