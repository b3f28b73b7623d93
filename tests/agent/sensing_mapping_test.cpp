#include <gtest/gtest.h>

#include "agent/tasks/mapping_task.hpp"
#include "agent/tasks/sensing_task.hpp"
#include "test_world.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;

TEST(Sensing, RaysOnTheEvaderGiveASightingNearItsTruePosition) {
  const AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  fake::TestWorld w = fake::EmptyWorld(c);
  w.other = Pose2{300 * kIn, 200 * kIn, 1.0};
  const SensorFrame f = fake::MakeFrame(c, w, {100 * kIn, 100 * kIn, 0.3}, 7);
  AgentState state;
  state.frame = f;
  state.now_s = f.now_s();
  SensingTask task(c.footprint);
  task.Run(state);
  ASSERT_EQ(state.sightings.size(), 1u);
  const Sighting& s = state.sightings[0];
  EXPECT_TRUE(state.sees_other);
  EXPECT_EQ(s.robot_id, "evader");
  EXPECT_EQ(s.robot_class, RobotClass::kEvader);
  EXPECT_DOUBLE_EQ(s.t_s, 7 * 0.05);
  EXPECT_GE(s.rays, 2);
  // Within a few inches of the centroid (the robot is 18 in long).
  EXPECT_LT((s.position - w.other->position()).norm(), 4 * kIn);
  EXPECT_DOUBLE_EQ(state.first_sighting_s, 7 * 0.05);
}

TEST(Sensing, NoRobotHitGivesNoSightingAndKeepsTheHistory) {
  const AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  fake::TestWorld w = fake::EmptyWorld(c);
  w.other = Pose2{300 * kIn, 200 * kIn, 1.0};
  SensingTask task(c.footprint);
  AgentState state;
  state.frame = fake::MakeFrame(c, w, {100 * kIn, 100 * kIn, 0.3}, 1);
  task.Run(state);
  w.other.reset();
  state.frame = fake::MakeFrame(c, w, {100 * kIn, 100 * kIn, 0.3}, 2);
  task.Run(state);
  EXPECT_FALSE(state.sees_other);
  EXPECT_EQ(state.sightings.size(), 1u);  // the earlier one stays
}

TEST(Sensing, InradiusOfTheDefaultRobot) {
  // 18 x 12 in: area 108 in^2, sides 18.97 in: r = 108 / 24.97 = 4.325 in.
  EXPECT_NEAR(Inradius(TriangleShape{}) / kIn, 4.325, 1e-3);
}

SensorFrame OneRay(double angle, double distance, RayHit hit) {
  SensorFrame f;
  f.pose = {10.5 * kIn, 10.5 * kIn, 0.0};
  VisionRay r;
  r.angle_rad = angle;
  r.distance_m = distance;
  r.hit = hit;
  if (hit == RayHit::kRobot) {
    r.robot_index = 0;
    r.robot_class = RobotClass::kEvader;
    f.robot_ids = {"evader"};
  }
  f.rays = {r};
  return f;
}

TEST(Mapping, ARayMarksItsCellsFreeAndItsHitCellOccupied) {
  OccupancyGrid g(40, 40, kIn, Vec2::Zero());
  // From the centre of cell (10, 10) along +x; an obstacle cell's face is at x = 20 in, 9.5 in on.
  IntegrateRays(OneRay(0.0, static_cast<float>(9.5 * kIn), RayHit::kObstacle), g);
  for (int x = 10; x < 20; ++x) EXPECT_EQ(g.At(x, 10), Cell::kFree) << x;
  EXPECT_EQ(g.At(20, 10), Cell::kOccupied);
  EXPECT_EQ(g.At(21, 10), Cell::kUnknown);
  EXPECT_EQ(g.At(10, 11), Cell::kUnknown);
}

TEST(Mapping, RobotHitsAreNotObstaclesAndKnownObstaclesStay) {
  OccupancyGrid g(40, 40, kIn, Vec2::Zero());
  g.Set(15, 10, Cell::kOccupied);
  IntegrateRays(OneRay(0.0, static_cast<float>(9.5 * kIn), RayHit::kRobot), g);
  EXPECT_EQ(g.At(20, 10), Cell::kUnknown);  // the robot's cell is not marked
  EXPECT_EQ(g.At(19, 10), Cell::kFree);
  EXPECT_EQ(g.At(15, 10), Cell::kOccupied);
}

// Two obstacle rays 2 degrees apart from (10.5, 10.5) in, along +x, hitting at `distance_in`.
SensorFrame TwoRays(double distance_in, RayHit second = RayHit::kObstacle) {
  SensorFrame f = OneRay(0.0, distance_in * kIn, RayHit::kObstacle);
  VisionRay r = f.rays[0];
  r.angle_rad = DegToRad(2.0);
  r.hit = second;
  f.rays.push_back(r);
  return f;
}

TEST(Mapping, AGapBetweenNeighbouringHitsNarrowerThanTheRobotIsClosed) {
  // At 150 in the two hit points are 5.2 in apart: a wall seen as dots, closed between them.
  OccupancyGrid g(400, 400, kIn, Vec2::Zero());
  std::vector<CellIndex> added;
  CloseNarrowGaps(TwoRays(150.0), 12 * kIn, g, &added);
  EXPECT_GE(added.size(), 4u);
  const Vec2 mid = Vec2(10.5 * kIn, 10.5 * kIn) +
                   150.0 * kIn * Vec2(std::cos(DegToRad(1.0)), std::sin(DegToRad(1.0)));
  EXPECT_EQ(g.At(g.WorldToCell(mid)), Cell::kOccupied);
  // At 400 in they are 14 in apart: a gap the robot may pass, left open.
  OccupancyGrid wide(800, 800, kIn, Vec2::Zero());
  CloseNarrowGaps(TwoRays(400.0), 12 * kIn, wide);
  for (Cell c : wide.cells()) EXPECT_NE(c, Cell::kOccupied);
  // A robot is not an obstacle: nothing is drawn to it.
  OccupancyGrid robot(400, 400, kIn, Vec2::Zero());
  CloseNarrowGaps(TwoRays(150.0, RayHit::kRobot), 12 * kIn, robot);
  for (Cell c : robot.cells()) EXPECT_NE(c, Cell::kOccupied);
}

TEST(Mapping, AFullScanOfAWallMarksTheWall) {
  AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  fake::TestWorld w = fake::EmptyWorld(c);
  fake::FillBox(w.grid, {200 * kIn, 0}, {209 * kIn, 599 * kIn});
  const SensorFrame f = fake::MakeFrame(c, w, {100 * kIn, 300 * kIn, 0.0}, 0);
  OccupancyGrid belief(600, 600, kIn, Vec2::Zero());
  IntegrateRays(f, belief);
  int wall_rays = 0;
  for (const VisionRay& r : f.rays) {
    if (r.hit != RayHit::kObstacle) continue;
    const double a = f.pose.theta + r.angle_rad;
    const Vec2 p = f.pose.position() + (r.distance_m + 1e-4) * Vec2(std::cos(a), std::sin(a));
    if (!belief.ContainsWorld(p)) continue;  // the world's edge
    ++wall_rays;
    EXPECT_EQ(belief.At(belief.WorldToCell(p)), Cell::kOccupied);
  }
  EXPECT_GT(wall_rays, 50);  // about 67 rays of 180 reach the wall within 240 in
  for (int y = 0; y < 600; ++y) {
    for (int x = 0; x < 600; ++x) {
      const Cell b = belief.At(x, y);
      if (b == Cell::kOccupied && x != 200)
        ADD_FAILURE() << "occupied off the wall " << x << "," << y;
      if (b == Cell::kFree && w.grid.At(x, y) == Cell::kOccupied) ADD_FAILURE() << "free " << x;
    }
  }
  EXPECT_EQ(belief.At(150, 300), Cell::kFree);
  EXPECT_EQ(belief.At(250, 300), Cell::kUnknown);  // hidden behind the wall
}

}  // namespace
}  // namespace pe::agent
