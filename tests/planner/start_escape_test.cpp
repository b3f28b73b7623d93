// The robot stands where it cannot turn onto any way out: the planner tries spots on the line of
// its heading as a new first knot (PlannerSettings::start_escape_m, docs/DESIGN.md section 11.8).

#include <gtest/gtest.h>

#include <cstdint>

#include "agent/planner/planner.hpp"
#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

// A dead-end corridor 0.5 m wide (too narrow to turn in: the robot's turning disc is 0.61 m
// across) from y = 2 m up to a closed top at y = 3.5 m, open below.
OccupancyGrid Corridor() {
  OccupancyGrid g = test::FreeMap(200);
  test::FillDeadEnd(g, 1.80, 2.30, 2.00, 3.50);
  return g;
}

// The robot inside, 0.4 m in, facing the closed top; the goal below the corridor.
Planner MakePlanner(double start_escape_m) {
  PlannerSettings s;
  s.start_escape_m = start_escape_m;
  return test::PlannerFor(s, {2.05, 2.4, kPi / 2}, {2.05, 0.8}, 3);
}

TEST(StartEscape, ARobotThatCannotTurnWhereItStandsBacksOutAtOnce) {
  const OccupancyGrid g = Corridor();
  Planner planner = MakePlanner(1.0);
  planner.RunCycles(g, 25);  // one tick of the agent's budget
  ASSERT_TRUE(planner.BestFeasible());
  const Path& best = planner.Best();
  EXPECT_TRUE(best.reverse_first);
  // Knot 1 lies on the line of the robot's heading, behind it and out of the corridor, where
  // the robot has room to turn.
  EXPECT_NEAR(best.knots[1].x(), 2.05, 1e-9);
  EXPECT_LT(best.knots[1].y(), 2.0);
  EXPECT_GE(planner.stats().start_escapes, 1u);
}

// Ticks (25 cycles each) until the best path is feasible, at most 200, for a robot beside a
// wall that ends 0.3 m ahead of it: close enough that any turn swings a corner into the wall. The
// goal lies behind the wall, so the way is ahead past its end, then round.
struct Escape {
  int ticks = 0;
  bool blocked_at_robot_once =
      false;                        // a tick ended with the best path blocked at the robot's turn
  bool feasible_after_that = true;  // ... and the tick after it found a feasible path
};
Escape BesideAWall(double x_m, std::uint64_t seed, double start_escape_m) {
  OccupancyGrid g = test::FreeMap(200);
  test::FillBox(g, 2.00, 0.50, 2.10, 2.60);
  PlannerSettings s;
  s.start_escape_m = start_escape_m;
  Planner planner = test::PlannerFor(s, {x_m, 2.3, kPi / 2}, {2.6, 1.5}, seed);
  Escape e;
  bool was_blocked = false;
  for (; e.ticks < 200 && !planner.BestFeasible(); ++e.ticks) {
    planner.RunCycles(g, 25);
    if (was_blocked && !planner.BestFeasible()) e.feasible_after_that = false;
    was_blocked = planner.Best().collides && planner.Best().first_blocked_turn == 0;
    e.blocked_at_robot_once = e.blocked_at_robot_once || was_blocked;
  }
  return e;
}

TEST(StartEscape, ARobotBesideAWallFindsTheWayOutSooner) {
  int with = 0, without = 0, blocked = 0;
  for (const double x : {1.82, 1.83, 1.84}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const Escape on = BesideAWall(x, seed, 1.0);
      const Escape off = BesideAWall(x, seed, 0.0);
      with += on.ticks;
      without += off.ticks;
      blocked += on.blocked_at_robot_once;
      // Blocked at its own turn, the robot has a feasible path by the next tick.
      EXPECT_TRUE(on.feasible_after_that) << "x " << x << " seed " << seed;
    }
  }
  EXPECT_GE(blocked, 5);  // the case arises
  EXPECT_LT(2 * with, without) << "ticks to a feasible path, with " << with << ", without "
                               << without;
}

TEST(StartEscape, ARobotFreeToTurnIsLeftAlone) {
  OccupancyGrid g = test::FreeMap(200);
  Planner planner = MakePlanner(1.0);
  for (int tick = 0; tick < 5; ++tick) planner.RunCycles(g, 25);
  EXPECT_TRUE(planner.BestFeasible());
  EXPECT_EQ(planner.stats().start_escapes_tried, 0u);
}

}  // namespace
}  // namespace pe::planner
