// The turn-round watch (agent/tasks/turn_round_watch.hpp) and what it does for the stuck detector
// inside motor control: a U-turn is a new attempt however many ticks the plan takes to swing round.

#include <gtest/gtest.h>

#include <cmath>

#include "agent/reactive/trail.hpp"
#include "agent/state.hpp"
#include "agent/tasks/motor_control_task.hpp"
#include "agent/tasks/turn_round_watch.hpp"
#include "common/geometry.hpp"
#include "test_world.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;
constexpr double kTurnRad = 2.0 * kPi / 3.0;

Trail DroveEast(double to_x_m) {
  Trail trail(2 * kIn, 40);
  for (double x = 1.0; x <= to_x_m + 1e-9; x += 0.01) trail.Record({x, 1.0});
  return trail;
}

Vec2 Ahead(const Vec2& from, double angle_rad) {
  return from + 0.3 * Vec2(std::cos(angle_rad), std::sin(angle_rad));
}

TEST(Trail, PointBackIsThatFarAlongTheWayTheRobotCame) {
  Trail trail(2 * kIn, 40);
  EXPECT_FALSE(trail.PointBack({1.0, 1.0}, 0.1));  // nothing recorded
  for (double x = 1.0; x <= 2.0 + 1e-9; x += 0.01) trail.Record({x, 1.0});
  const std::optional<Vec2> back = trail.PointBack({2.0, 1.0}, 0.3);
  ASSERT_TRUE(back);
  EXPECT_NEAR(back->x(), 1.7, 2 * kIn);
  EXPECT_NEAR(back->y(), 1.0, 1e-12);
  EXPECT_FALSE(trail.PointBack({2.0, 1.0}, 40 * 2 * kIn + 0.1));  // longer than the trail kept
}

// The cause of most stuck firings on moving robots: the plan's first heading swung round in steps
// of under 120 degrees a tick (a knot sideways first, as the map filled in), so a rule comparing
// one tick's plan with the last never saw a U-turn. Against the direction of travel it is one.
TEST(TurnRoundWatch, APlanSwingingRoundOverSeveralTicksIsOneTurnRound) {
  const Trail trail = DroveEast(2.0);
  TurnRoundWatch watch(kTurnRad, 12 * kIn);
  const Vec2 at(2.0, 1.0);
  int turned = 0;
  double turned_at_rad = 0.0;
  for (const double a : {0.0, 0.5, 1.1, 1.7, 2.3, 2.9, kPi, -2.9, kPi}) {
    if (watch.Update(at, Ahead(at, a), trail)) {
      ++turned;
      turned_at_rad = a;
    }
  }
  EXPECT_EQ(turned, 1);
  EXPECT_DOUBLE_EQ(turned_at_rad, 2.3);  // the first step past 120 degrees off the travel
}

TEST(TurnRoundWatch, SteeringAheadOrSidewaysIsNotTurningRound) {
  const Trail trail = DroveEast(2.0);
  TurnRoundWatch watch(kTurnRad, 12 * kIn);
  for (const double a : {0.0, 1.0, 1.9, -1.9, 0.3, -1.0}) {
    EXPECT_FALSE(watch.Update({2.0, 1.0}, Ahead({2.0, 1.0}, a), trail)) << a;
  }
}

TEST(TurnRoundWatch, NoDirectionOfTravelYetIsNoTurnRound) {
  Trail trail(2 * kIn, 40);
  trail.Record({1.0, 1.0});
  trail.Record({1.1, 1.0});  // 4 in of trail, less than the 12 in the direction is taken over
  TurnRoundWatch watch(kTurnRad, 12 * kIn);
  EXPECT_FALSE(watch.Update({1.1, 1.0}, Ahead({1.1, 1.0}, kPi), trail));
}

// Once the robot travels the new way, the next dead end is a turn round again.
TEST(TurnRoundWatch, EachReversalAfterTravelCountsAgain) {
  Trail trail(2 * kIn, 40);
  TurnRoundWatch watch(kTurnRad, 12 * kIn);
  int turned = 0;
  Vec2 p(1.0, 1.0);
  for (int leg = 0; leg < 3; ++leg) {
    const double heading = leg % 2 == 0 ? 0.0 : kPi;
    for (int i = 0; i < 50; ++i) {  // 0.5 m along the leg, steering along it
      p += 0.01 * Vec2(std::cos(heading), 0.0);
      trail.Record(p);
      turned += watch.Update(p, Ahead(p, heading), trail);
    }
    turned += watch.Update(p, Ahead(p, heading + kPi), trail);  // the dead end: back the other way
  }
  EXPECT_EQ(turned, 3);
}

// Motor control end to end: the robot drives 1.2 m east along its path for 1.4 s, the plan swings
// round through north over five ticks (a dead end seen ahead), and the robot drives 1.2 m back
// west. No window of 3 s without 18 in of net progress spans anything but the U-turn, so the
// robot is never found stuck.
TEST(MotorControl, AUTurnOverSeveralTicksIsNotStuck) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  MotorControlTask task(c, 0.05);
  fake::TestWorld w = fake::EmptyWorld(c);
  AgentState s;
  s.belief = w.grid;
  const double v = 0.85;  // [m/s]
  Pose2 pose{3.0, 3.0, 0.0};
  bool stuck = false;
  std::int64_t tick = 0;
  const auto run = [&](const Vec2& goal) {
    s.pose = pose;
    s.frame = fake::MakeFrame(c, w, pose, tick++);
    s.now_s = s.frame.now_s();
    s.behaviour.goal = goal;
    s.path = PlannedPath{{pose.position(), goal}};
    task.Run(s);
    stuck = stuck || s.stuck;
  };
  for (int i = 0; i < 28; ++i) {
    run({6.0, 3.0});
    pose.x += v * 0.05;
  }
  const Vec2 at = pose.position();
  for (const double a : {0.6, 1.2, 1.8, 2.4, 3.0}) {  // the plan swings round, the robot turns
    run(at + 2.0 * Vec2(std::cos(a), std::sin(a)));
    pose.theta = a;
  }
  pose.theta = kPi;
  for (int i = 0; i < 40; ++i) {
    run({0.5, 3.0});
    pose.x -= v * 0.05;
  }
  EXPECT_FALSE(stuck);
}

}  // namespace
}  // namespace pe::agent
