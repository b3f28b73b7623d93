#include "agent/planner/start_footprint.hpp"

#include <gtest/gtest.h>

#include "agent/planner/planner.hpp"
#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

using test::kRes;

// A wall along the bottom of the map (cell centres up to y = 0.5 m: its face at 0.5127 m) and a
// robot parallel to it, heading +x, its centroid 7.5 in above the face: its rear corners
// (6 in out) clear the wall by 1.5 in, but it stands inside the planner's margin band (6 + 2 in)
// and inside the disc a turn in place needs (8.5 + 2 in).
struct NearWall {
  NearWall() : grid(test::FreeMap(200)) {
    test::FillBox(grid, 0.0, 0.0, 200 * kRes, 0.5);
    map.Rebuild(grid);
  }
  static constexpr double kFaceM = 0.5 + 0.5 * kRes;
  static constexpr double kMarginM = 0.05;
  TriangleShape shape;
  FootprintRadii radii = FootprintRadii::For(shape, kMarginM);
  OccupancyGrid grid;
  ClearanceMap map{radii.outer_m, radii.band_m};
  FootprintChecker checker{radii, map};
  StartFootprint start{shape, checker, map};
  Vec2 robot{1.0, kFaceM + 7.5 * kRes};
};

TEST(StartFootprint, ConservativeChecksFailWhereTheRobotStands) {
  const NearWall w;
  ASSERT_FALSE(
      TriangleHitsOccupied(w.grid, TriangleVertices({w.robot.x(), w.robot.y(), 0.0}, w.shape)));
  EXPECT_FALSE(w.checker.TurnFree(w.robot, 0.0, 0.0));
  EXPECT_GT(w.checker.SegmentCollisions(w.robot, w.robot + Vec2(1.0, 0.0)).runs, 0);
}

TEST(StartFootprint, TheExactTriangleMayTurnALittleButNotSwingItsCornerIntoTheWall) {
  const NearWall w;
  // The rear right corner (8.5 in out, at -135 deg) meets the wall once turned 17 deg left.
  EXPECT_TRUE(w.start.TurnFree(w.robot, 0.0, 0.2));
  EXPECT_TRUE(w.start.TurnFree(w.robot, 0.0, -0.1));
  EXPECT_FALSE(w.start.TurnFree(w.robot, 0.0, kPi / 3.0));
  EXPECT_FALSE(w.start.TurnFree(w.robot, 0.0, kPi / 3.0));
  // Turning right brings the apex (12 in out) down into it.
  EXPECT_FALSE(w.start.TurnFree(w.robot, 0.0, -kPi / 3.0));
}

TEST(StartFootprint, DrivingOnAlongTheWallOrOffItIsFreeIntoItIsNot) {
  const NearWall w;
  const auto hits = [&](const Vec2& b) {
    const Vec2 d = b - w.robot;
    return w.start.SegmentHits(w.robot, b, std::atan2(d.y(), d.x()),
                               w.checker.SegmentCollisions(w.robot, b));
  };
  EXPECT_EQ(hits(w.robot + Vec2(1.5, 0.0)).runs, 0);   // along it, 7.5 in off: the robot fits
  EXPECT_EQ(hits(w.robot + Vec2(1.5, 0.2)).runs, 0);   // leaving the band, 7.6 deg
  EXPECT_GT(hits(w.robot + Vec2(1.5, -0.3)).runs, 0);  // into the wall
  // A run that starts away from the robot is not the start's: a second wall ahead still counts.
  NearWall v;
  test::FillBox(v.grid, 2.0, 0.0, 2.2, 200 * kRes);
  v.map.Rebuild(v.grid);
  const Vec2 b = v.robot + Vec2(1.5, 0.0);
  const FootprintChecker::Hits h =
      v.start.SegmentHits(v.robot, b, 0.0, v.checker.SegmentCollisions(v.robot, b));
  EXPECT_EQ(h.runs, 1);
}

// The planner, started where the robot stands next to the wall, finds a feasible way off it to a
// goal above (before, every path collided at knot 0).
TEST(StartFootprint, ThePlannerFindsAWayOffTheWall) {
  const NearWall w;
  PlannerSettings s;
  s.clearance_margin_m = NearWall::kMarginM;
  Planner planner(s, w.shape, 7);
  planner.SetStart({w.robot.x(), w.robot.y(), 0.0});
  planner.SetGoal({2.5, 3.5});
  planner.RunCycles(w.grid, 400);
  ASSERT_TRUE(planner.HasPath());
  EXPECT_TRUE(planner.BestFeasible());
}

}  // namespace
}  // namespace pe::planner

namespace pe::planner {
namespace {

// A dead end 20 in wide, closed at the top: wide enough to drive in (band 8 in + cell), too
// narrow to turn round in (the apex sweeps 12 in). The robot stands in it facing the closed end;
// the goal lies just outside its mouth, behind the robot.
OccupancyGrid NarrowDeadEnd() {
  OccupancyGrid g = test::FreeMap(200);
  const double half = 10.0 * kRes;
  test::FillDeadEnd(g, 2.0 - half - kRes, 2.0 + half + kRes, 1.0, 1.9, 0.1 - kRes, 0.1);
  return g;
}

Planner DeadEndPlanner(double max_reverse_m) {
  PlannerSettings s;
  s.max_reverse_m = max_reverse_m;
  return test::PlannerFor(s, {2.0, 1.4, kPi / 2}, {2.0, 0.6}, 5);
}

TEST(ReverseFirst, TooNarrowToTurnTheRobotBacksOutOfADeadEnd) {
  const OccupancyGrid g = NarrowDeadEnd();
  Planner planner = DeadEndPlanner(1.0);
  planner.RunCycles(g, 200);
  ASSERT_TRUE(planner.BestFeasible());
  EXPECT_TRUE(planner.Best().reverse_first);
}

TEST(ReverseFirst, WithoutReversingEveryPathCollidesWhereTheRobotStands) {
  const OccupancyGrid g = NarrowDeadEnd();
  Planner planner = DeadEndPlanner(0.0);
  planner.RunCycles(g, 200);
  EXPECT_FALSE(planner.BestFeasible());
  EXPECT_FALSE(planner.Best().reverse_first);
}

TEST(ReverseFirst, InTheOpenTheRobotTurnsRatherThanReverses) {
  Planner planner = DeadEndPlanner(1.0);
  planner.RunCycles(test::FreeMap(200), 200);
  ASSERT_TRUE(planner.BestFeasible());
  EXPECT_FALSE(planner.Best().reverse_first);
}

}  // namespace
}  // namespace pe::planner
