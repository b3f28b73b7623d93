// The evader's mode state machine: go to goal, flee, evade, back to the goal after the set time
// without sight, random walk from any mode and back; only the allowed transitions ever happen.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "agent/behaviour/evader.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;
constexpr double kTick = 0.05;

Vec2 In(double x, double y) { return {x * kIn, y * kIn}; }

OccupancyGrid Room() {
  // 300 x 300 in, known, with a wall in the middle to hide behind.
  OccupancyGrid g(300, 300, kIn, Vec2::Zero(), Cell::kFree);
  for (int k = 0; k < 300; ++k) {
    g.Set(k, 0, Cell::kOccupied);
    g.Set(k, 299, Cell::kOccupied);
    g.Set(0, k, Cell::kOccupied);
    g.Set(299, k, Cell::kOccupied);
  }
  for (int y = 100; y < 200; ++y) g.Set(150, y, Cell::kOccupied);
  return g;
}

class EvaderTest : public ::testing::Test {
 protected:
  BehaviourOutput Step(double t, std::optional<Vec2> seen = std::nullopt, bool stuck = false) {
    const BehaviourInput in{t, pose_, belief_, seen, stuck, false, false};
    return evader_.Step(in);
  }
  // Drives the evader into flee (pursuer at 50 in, goal at ~250 in), then out of sight.
  double EnterEvade(double t) {
    Step(t, In(100, 50));
    EXPECT_EQ(evader_.mode(), EvaderMode::kFlee);
    t += 0.3;
    Step(t);
    EXPECT_EQ(evader_.mode(), EvaderMode::kEvade);
    return t;
  }

  OccupancyGrid belief_ = Room();
  Pose2 pose_{In(50, 50).x(), In(50, 50).y(), 0.0};
  Vec2 goal_ = In(50, 280);
  EvaderBehaviour evader_{goal_};
};

TEST_F(EvaderTest, GoesToItsGoal) {
  const BehaviourOutput out = Step(0.0);
  EXPECT_EQ(out.mode_name, "go_to_goal");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_EQ(*out.goal, goal_);
  EXPECT_FALSE(out.flee);
}

TEST_F(EvaderTest, FleesWhenThePursuerIsSeenAndCloserThanTheGoal) {
  Step(0.0);
  const BehaviourOutput out = Step(0.05, In(100, 50));  // pursuer 50 in away, goal 230 in
  EXPECT_EQ(out.mode_name, "flee");
  EXPECT_TRUE(out.flee);
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_EQ(*out.goal, goal_);  // the goal is kept; the planner rewards turning
}

TEST_F(EvaderTest, DoesNotFleeWhenTheGoalIsCloser) {
  pose_ = Pose2{In(50, 250).x(), In(50, 250).y(), 0.0};  // goal 30 in away
  Step(0.0);
  const BehaviourOutput out = Step(0.05, In(150, 250));  // pursuer 100 in away
  EXPECT_EQ(out.mode_name, "go_to_goal");
  EXPECT_FALSE(out.flee);
}

TEST_F(EvaderTest, EvadesToAPointHiddenFromThePursuerOnceLineOfSightIsBroken) {
  Step(0.0);
  Step(0.05, In(100, 50));
  EXPECT_EQ(Step(0.1).mode_name, "flee");  // one frame without sight: still fleeing
  const BehaviourOutput out = Step(0.4);
  EXPECT_EQ(out.mode_name, "evade");
  EXPECT_FALSE(out.flee);
  ASSERT_TRUE(out.goal.has_value());
  ASSERT_TRUE(evader_.hiding_point().has_value());
  EXPECT_EQ(*out.goal, *evader_.hiding_point());
  // Hidden from where the pursuer was seen (behind the middle wall), not merely less visible
  // overall, and not straight at the pursuer.
  const VisibilityField field(belief_);
  EXPECT_FALSE(field.LineOfSight(In(100, 50), *out.goal));
  const Vec2 to_hide = (*out.goal - In(50, 50)).normalized();
  EXPECT_LT(to_hide.dot(Vec2(1.0, 0.0)), std::cos(DegToRad(30.0)));  // not at the pursuer
}

TEST_F(EvaderTest, GoalResumesAfterTheSetTimeWithoutSightAndNotBefore) {
  const double last_seen = 1.0;
  Step(0.0);
  EnterEvade(last_seen);
  double t = last_seen + 0.3;
  for (; t < last_seen + 4.95 - 1e-9; t += kTick) {
    ASSERT_EQ(Step(t).mode_name, "evade") << "t - last seen = " << t - last_seen;
  }
  const BehaviourOutput out = Step(last_seen + 5.0);
  EXPECT_EQ(out.mode_name, "go_to_goal");
  EXPECT_EQ(*out.goal, goal_);
}

TEST_F(EvaderTest, SeenAgainWhileEvadingFleesAgainAndRestartsTheClock) {
  Step(0.0);
  double t = EnterEvade(1.0);
  t += 3.0;
  EXPECT_EQ(Step(t, In(120, 60)).mode_name, "flee");
  t += 0.3;
  EXPECT_EQ(Step(t).mode_name, "evade");
  EXPECT_EQ(Step(t + 4.0).mode_name, "evade");  // 4.3 s since the new sighting
  EXPECT_EQ(Step(t + 4.8).mode_name, "go_to_goal");
}

TEST_F(EvaderTest, RandomWalkFromEveryModeReturnsToIt) {
  for (const EvaderMode from : {EvaderMode::kGoToGoal, EvaderMode::kFlee, EvaderMode::kEvade}) {
    EvaderBehaviour e(goal_);
    double t = 0.0;
    const auto step = [&](std::optional<Vec2> seen, bool stuck) {
      const BehaviourInput in{t, pose_, belief_, seen, stuck, false, false};
      const BehaviourOutput out = e.Step(in);
      t += kTick;
      return out;
    };
    step(std::nullopt, false);
    if (from != EvaderMode::kGoToGoal) step(In(100, 50), false);
    if (from == EvaderMode::kEvade) {
      t += 0.3;
      step(std::nullopt, false);
    }
    ASSERT_EQ(e.mode(), from);
    BehaviourOutput out =
        step(from == EvaderMode::kFlee ? std::optional(In(100, 50)) : std::nullopt,
             /*stuck=*/true);
    EXPECT_EQ(out.mode_name, "random_walk");
    EXPECT_TRUE(out.random_walk);
    t += 1.0;
    EXPECT_EQ(step(std::nullopt, false).mode_name, "random_walk");
    t += 2.0;  // past random_walk_s = 3 s
    // Seen again while returning to flee keeps it fleeing; otherwise it is back where it was.
    out = step(from == EvaderMode::kFlee ? std::optional(In(100, 50)) : std::nullopt, false);
    EXPECT_EQ(e.mode(), from) << out.mode_name;
    EXPECT_FALSE(out.random_walk);
  }
}

TEST_F(EvaderTest, OnlyAllowedTransitionsHappen) {
  const std::set<std::pair<EvaderMode, EvaderMode>> allowed = {
      {EvaderMode::kGoToGoal, EvaderMode::kFlee},
      {EvaderMode::kFlee, EvaderMode::kEvade},
      {EvaderMode::kEvade, EvaderMode::kFlee},
      {EvaderMode::kEvade, EvaderMode::kGoToGoal},
      {EvaderMode::kGoToGoal, EvaderMode::kRandomWalk},
      {EvaderMode::kFlee, EvaderMode::kRandomWalk},
      {EvaderMode::kEvade, EvaderMode::kRandomWalk},
  };
  std::map<std::pair<EvaderMode, EvaderMode>, int> seen_transitions;
  // Alternating phases in and out of sight of random length (0.1 to 8 s), now and then stuck.
  std::mt19937_64 rng(17);
  std::bernoulli_distribution in_sight(0.5), stuck(0.005);
  std::uniform_real_distribution<double> coord(20, 280), phase_s(0.1, 8.0);
  EvaderBehaviour e(goal_);
  EvaderMode before_walk = EvaderMode::kGoToGoal;
  EvaderMode prev = e.mode();
  bool seen_phase = false;
  double phase_end_s = 0.0;
  Vec2 pursuer = Vec2::Zero();
  for (int i = 0; i < 6000; ++i) {
    const double t = i * kTick;
    if (t >= phase_end_s) {
      seen_phase = in_sight(rng);
      phase_end_s = t + phase_s(rng);
      pursuer = In(coord(rng), coord(rng));
    }
    std::optional<Vec2> seen;
    if (seen_phase) seen = pursuer;
    const BehaviourInput in{t, pose_, belief_, seen, stuck(rng), false, false};
    e.Step(in);
    const EvaderMode now = e.mode();
    if (now != prev) {
      ++seen_transitions[{prev, now}];
      if (now == EvaderMode::kRandomWalk) before_walk = prev;
      if (prev == EvaderMode::kRandomWalk) {
        // Back to the mode it left, or on from it by one allowed step in the same frame.
        EXPECT_TRUE(now == before_walk || allowed.count({before_walk, now}))
            << static_cast<int>(before_walk) << " -> " << static_cast<int>(now);
      } else {
        EXPECT_TRUE(allowed.count({prev, now}))
            << static_cast<int>(prev) << " -> " << static_cast<int>(now);
      }
    }
    prev = now;
  }
  // Every allowed transition happened at least once in this run.
  for (const auto& tr : allowed) EXPECT_GT(seen_transitions[tr], 0);
}

TEST_F(EvaderTest, AccountsTheTimeInEachMode) {
  Step(0.0);
  Step(1.0, In(100, 50));  // 1 s of go_to_goal, then flee
  Step(1.3);               // 0.3 s of flee, then evade
  Step(2.0);               // 0.7 s of evade
  const auto& s = evader_.ModeSeconds();
  EXPECT_NEAR(s[0], 1.0, 1e-9);
  EXPECT_NEAR(s[1], 0.3, 1e-9);
  EXPECT_NEAR(s[2], 0.7, 1e-9);
  EXPECT_NEAR(s[3], 0.0, 1e-9);
}

}  // namespace
}  // namespace pe::behaviour
