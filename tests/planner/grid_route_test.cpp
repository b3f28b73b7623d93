#include "agent/planner/grid_route.hpp"

#include <gtest/gtest.h>

#include "agent/planner/planner.hpp"
#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

using test::kRes;

// A dead-end corridor 1 m wide from y = 0.6 m up to a closed top at y = 4 m, the robot inside
// near its top facing up, the goal just above the top: the only way is 3.5 m back down, out and
// up the outside (about 9 m), a detour the evolutionary operators do not find.
OccupancyGrid DeadEnd(bool closed_below) {
  OccupancyGrid g = test::FreeMap(200);
  test::FillDeadEnd(g, 1.50, 2.50, 0.6, 4.1);
  if (closed_below) test::FillBox(g, 1.40, 0.6, 2.60, 0.7);
  return g;
}

Planner MakePlanner(int route_interval_cycles) {
  PlannerSettings s;
  s.route_interval_cycles = route_interval_cycles;
  return test::PlannerFor(s, {2.0, 3.0, kPi / 2}, {2.0, 4.6}, 3);
}

TEST(GridRoute, ThePlannerGetsOutOfADeadEndByTheLongWayRound) {
  const OccupancyGrid g = DeadEnd(false);
  Planner planner = MakePlanner(200);
  planner.RunCycles(g, 50);
  ASSERT_TRUE(planner.BestFeasible());
  EXPECT_FALSE(planner.NoRoute());
  EXPECT_GE(planner.stats().routes_seeded, 1u);
  // The long way round: out at the bottom of the corridor.
  double lowest = 10.0;
  for (int i = 0; i < planner.Best().size; ++i)
    lowest = std::min(lowest, planner.Best().knots[i].y());
  EXPECT_LT(lowest, 0.6);
}

TEST(GridRoute, WithoutRoutesTheOperatorsAloneStayStuckInTheDeadEnd) {
  const OccupancyGrid g = DeadEnd(false);
  Planner planner = MakePlanner(0);
  planner.RunCycles(g, 2000);
  EXPECT_FALSE(planner.BestFeasible());
  EXPECT_EQ(planner.stats().route_searches, 0u);
}

TEST(GridRoute, AGoalWalledOffOnTheMapHasNoRoute) {
  const OccupancyGrid g = DeadEnd(true);
  Planner planner = MakePlanner(200);
  planner.RunCycles(g, 50);
  EXPECT_FALSE(planner.BestFeasible());
  EXPECT_TRUE(planner.NoRoute());
}

TEST(GridRoute, RoutesKeepToTheBandAndTurnOnlyWhereThereIsRoom) {
  const OccupancyGrid g = DeadEnd(false);
  const FootprintRadii radii = FootprintRadii::For(TriangleShape{}, 0.05);
  ClearanceMap map(radii.outer_m, radii.band_m);
  map.Rebuild(g);
  const FootprintChecker checker(radii, map);
  const StartFootprint start(TriangleShape{}, checker, map);
  GridRoute route(checker, start, map, 6.0 * kRes);
  const std::optional<std::vector<Vec2>> knots =
      route.Find({2.0, 3.0, kPi / 2}, {2.0, 4.6}, 24, 0.35);
  ASSERT_TRUE(knots.has_value());
  ASSERT_GE(knots->size(), 3u);
  EXPECT_EQ(knots->front(), Vec2(2.0, 3.0));
  EXPECT_EQ(knots->back(), Vec2(2.0, 4.6));
  for (std::size_t i = 0; i + 1 < knots->size(); ++i) {
    EXPECT_TRUE(checker.SegmentFree((*knots)[i], (*knots)[i + 1])) << "segment " << i;
  }
  for (std::size_t i = 1; i + 1 < knots->size(); ++i) {
    // Any turn needs the rear-corner disc (and the margin) clear.
    EXPECT_GE(map.ClearanceLowerBound((*knots)[i]), radii.inner_m) << "knot " << i;
  }
}

}  // namespace
}  // namespace pe::planner
