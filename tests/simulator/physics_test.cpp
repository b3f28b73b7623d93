// Kinematics, collisions, sensors and the episode rules of the simulator.

#include <gtest/gtest.h>

#include <cmath>

#include "simulator/kinematics.hpp"
#include "simulator/simulation.hpp"
#include "simulator/world.hpp"
#include "tests/simulator/test_world.hpp"

namespace pe::sim {
namespace {

using test::FreeGrid;
using test::kRes;
using test::TwoRobots;

constexpr double kMax = 0.762;  // 30 in/s
constexpr double kBase = 0.3048;

TEST(Kinematics, StraightLineAtFullSpeed) {
  const Pose2 p = IntegrateDiffDrive({1.0, 2.0, kPi / 4}, Saturate({1.0, 1.0}, kMax), kBase, 2.0);
  EXPECT_NEAR(p.x, 1.0 + 2.0 * kMax * std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 2.0 * kMax * std::sin(kPi / 4), 1e-12);
  EXPECT_NEAR(p.theta, kPi / 4, 1e-12);
}

TEST(Kinematics, TurnInPlaceKeepsTheCentroid) {
  const double dt = 0.1;
  const Pose2 p = IntegrateDiffDrive({1.0, 2.0, 0.0}, Saturate({-1.0, 1.0}, kMax), kBase, dt);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.theta, 2.0 * kMax / kBase * dt, 1e-12);
}

TEST(Kinematics, ArcIsExactWhateverTheStepSize) {
  // Right wheel faster: a left (counter-clockwise) arc of radius R = v / omega.
  const WheelSpeeds w = Saturate({0.5, 1.0}, kMax);
  const double v = 0.75 * kMax;
  const double omega = 0.5 * kMax / kBase;
  const double t_quarter = (kPi / 2) / omega;
  const Pose2 one = IntegrateDiffDrive({0.0, 0.0, 0.0}, w, kBase, t_quarter);
  Pose2 many{0.0, 0.0, 0.0};
  for (int i = 0; i < 1000; ++i) many = IntegrateDiffDrive(many, w, kBase, t_quarter / 1000);
  const double r = v / omega;
  EXPECT_NEAR(one.x, r, 1e-9);
  EXPECT_NEAR(one.y, r, 1e-9);
  EXPECT_NEAR(one.theta, kPi / 2, 1e-9);
  EXPECT_NEAR(many.x, one.x, 1e-9);
  EXPECT_NEAR(many.y, one.y, 1e-9);
}

TEST(Kinematics, CommandsSaturateAtTheMaximumWheelSpeed) {
  const WheelSpeeds w = Saturate({3.0, -7.0}, kMax);
  EXPECT_DOUBLE_EQ(w.left_mps, kMax);
  EXPECT_DOUBLE_EQ(w.right_mps, -kMax);
  const WheelSpeeds nan = Saturate({std::nan(""), 0.5}, kMax);
  EXPECT_DOUBLE_EQ(nan.left_mps, 0.0);
  EXPECT_DOUBLE_EQ(nan.right_mps, 0.5 * kMax);
}

// Drives robot 0 with a constant command for `seconds`, 4 substeps of 50 ms ticks.
void Drive(World& w, const WheelCommand& cmd, double seconds) {
  w.SetCommand(0, cmd);
  for (int i = 0; i < static_cast<int>(seconds / 0.0125); ++i) w.Substep(0.0125);
}

TEST(Collision, SubstepIntoAWallIsRefused) {
  OccupancyGrid grid = FreeGrid();
  for (int y = 0; y < grid.height(); ++y) grid.Set(150, y, Cell::kOccupied);  // wall at x = 3.81 m
  const Scenario s = TwoRobots({3.0, 3.0, 0.0}, {1.0, 6.0, 0.0});
  World w(s, grid);
  Drive(w, {1.0, 1.0}, 3.0);
  EXPECT_TRUE(w.robot(0).blocked);
  EXPECT_FALSE(TriangleHitsOccupied(grid, w.robot(0).footprint));
  // The apex stopped within one substep's travel (< 1 cm) of the wall.
  const Vec2 apex = ApexPosition(w.robot(0).pose, s.robots[0].shape);
  EXPECT_LT(apex.x(), 150 * kRes);
  EXPECT_GT(apex.x(), 150 * kRes - kMax * 0.0125 - 1e-9);
  // Backing away is allowed again.
  const double stopped_x = w.robot(0).pose.x;
  Drive(w, {-1.0, -1.0}, 0.5);
  EXPECT_FALSE(w.robot(0).blocked);
  EXPECT_NEAR(w.robot(0).pose.x, stopped_x - 0.5 * kMax, 1e-9);
}

TEST(Collision, OnePixelDiagonalWallBlocksARobotFromEveryHeading) {
  // Cells (i, i): an 8-connected diagonal line, the thinnest wall a picture can draw.
  OccupancyGrid grid = FreeGrid();
  for (int i = 0; i < grid.width(); ++i) grid.Set(i, i, Cell::kOccupied);
  const Vec2 n = Vec2(1.0, -1.0).normalized();  // points to the x > y side
  const Vec2 c(150.5 * kRes, 150.5 * kRes);
  int tested = 0;
  for (int deg = 0; deg < 360; deg += 10) {
    const double th = DegToRad(deg);
    const Vec2 dir(std::cos(th), std::sin(th));
    if (std::abs(dir.dot(n)) < 0.2) continue;  // nearly parallel: would never reach the wall
    const Vec2 start = c - 1.0 * dir;
    const double side = (start - c).dot(n);
    const Scenario s = TwoRobots({start.x(), start.y(), th}, {0.3, 7.0, 0.0});
    World w(s, grid);
    Drive(w, {1.0, 1.0}, 4.0);
    ++tested;
    EXPECT_TRUE(w.robot(0).blocked) << "heading " << deg;
    EXPECT_GT((w.robot(0).pose.position() - c).dot(n) * side, 0.0) << "heading " << deg;
    for (const Vec2& v : w.robot(0).footprint) {
      EXPECT_GE((v - c).dot(n) * side, -kRes) << "heading " << deg;
    }
    // Every vision ray toward the wall stops at it.
    const double d = CastRay(grid, start, dir, 3.0);
    EXPECT_LT(d, 1.0 + 2 * kRes) << "heading " << deg;
  }
  EXPECT_GT(tested, 20);
}

TEST(Collision, RobotsDoNotPassThroughEachOtherButContactIsCapture) {
  const OccupancyGrid grid = FreeGrid();
  // Two evaders: they block each other.
  Scenario s = TwoRobots({1.0, 1.0, 0.0}, {2.0, 3.0, kPi});
  s.robots[0].role = Role::kEvader;
  s.robots.push_back(test::Robot("P9", Role::kPursuer, 6.0, 6.0, 0.0));
  s.robots[1].start = {2.0, 1.0, kPi};
  World w(s, grid);
  Drive(w, {1.0, 1.0}, 2.0);
  EXPECT_TRUE(w.robot(0).blocked);
  EXPECT_FALSE(TrianglesIntersect(w.robot(0).footprint, w.robot(1).footprint));
}

int FindRay(const pe::sensor_frame_t& f, double angle_rad) {
  int best = 0;
  for (int i = 0; i < f.num_rays; ++i) {
    if (std::abs(WrapAngle(f.ray_angle[i] - angle_rad)) <
        std::abs(WrapAngle(f.ray_angle[best] - angle_rad))) {
      best = i;
    }
  }
  return best;
}

TEST(Sensors, VisionRayHitsTheOtherRobotWithItsClassAndId) {
  const OccupancyGrid grid = FreeGrid();
  const Scenario s = TwoRobots({1.0, 1.0, 0.0}, {3.0, 1.0, 0.0});
  Simulation sim(s, grid, 7);
  pe::sensor_frame_t f;
  sim.FillFrame(0, f);
  ASSERT_EQ(f.num_rays, 180);
  const int i = FindRay(f, 0.0);
  EXPECT_EQ(f.ray_hit[i], int{pe::sensor_frame_t::HIT_ROBOT});
  EXPECT_EQ(f.ray_class[i], int{pe::sensor_frame_t::CLASS_EVADER});
  ASSERT_GE(f.ray_robot[i], 0);
  ASSERT_LT(f.ray_robot[i], f.num_robot_ids);
  EXPECT_EQ(f.robot_ids[f.ray_robot[i]], "E1");
  // The evader's base faces the pursuer: length/3 behind its centroid.
  EXPECT_NEAR(f.ray_distance[i], 2.0 - 0.4572 / 3, 1e-4);
  // Looking back, the evader sees the pursuer's apex.
  sim.FillFrame(1, f);
  const int j = FindRay(f, kPi);
  EXPECT_EQ(f.ray_hit[j], int{pe::sensor_frame_t::HIT_ROBOT});
  EXPECT_EQ(f.ray_class[j], int{pe::sensor_frame_t::CLASS_PURSUER});
  EXPECT_EQ(f.robot_ids[f.ray_robot[j]], "P1");
  EXPECT_NEAR(f.ray_distance[j], 2.0 - 2 * 0.4572 / 3, 1e-4);
  EXPECT_EQ(f.nonce, 7);
  EXPECT_EQ(f.robot_id, "E1");
  EXPECT_DOUBLE_EQ(f.x, 3.0);
}

TEST(Sensors, AWallBetweenHidesTheOtherRobot) {
  OccupancyGrid grid = FreeGrid();
  for (int y = 0; y < grid.height(); ++y) grid.Set(80, y, Cell::kOccupied);  // x = 2.03 m
  const Scenario s = TwoRobots({1.0, 1.0, 0.0}, {3.0, 1.0, 0.0});
  Simulation sim(s, grid, 7);
  pe::sensor_frame_t f;
  sim.FillFrame(0, f);
  const int i = FindRay(f, 0.0);
  EXPECT_EQ(f.ray_hit[i], int{pe::sensor_frame_t::HIT_OBSTACLE});
  EXPECT_NEAR(f.ray_distance[i], 80 * kRes - 1.0, 1e-4);
  EXPECT_EQ(f.num_robot_ids, 0);
  for (int k = 0; k < f.num_rays; ++k) EXPECT_NE(f.ray_hit[k], int{pe::sensor_frame_t::HIT_ROBOT});
}

TEST(Sensors, RangeSensorsMeasureFromTheApex) {
  OccupancyGrid grid = FreeGrid();
  for (int y = 0; y < grid.height(); ++y) grid.Set(60, y, Cell::kOccupied);  // x = 1.524 m
  const Scenario s = TwoRobots({1.524 - 0.3048 - 0.2, 1.0, 0.0}, {5.0, 5.0, 0.0});
  Simulation sim(s, grid, 1);
  pe::sensor_frame_t f;
  sim.FillFrame(0, f);
  // Apex is 0.2 m from the wall: the centre sensor (12 in) sees it, the +-45 deg ones (18 in)
  // reach it at 0.2 / cos(45 deg).
  EXPECT_NEAR(f.range_distance[0], 0.2, 1e-6);
  EXPECT_NEAR(f.range_distance[1], 0.2 / std::cos(kPi / 4), 1e-6);
  EXPECT_NEAR(f.range_distance[2], 0.2 / std::cos(kPi / 4), 1e-6);
  EXPECT_DOUBLE_EQ(f.range_max[0], 0.3048);
  // Turned away, nothing within range.
  const Scenario back = TwoRobots({1.0, 1.0, kPi}, {5.0, 5.0, 0.0});
  Simulation sim2(back, grid, 1);
  sim2.FillFrame(0, f);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(f.range_distance[k], f.range_max[k]);
}

TEST(Episode, TouchingTheEvaderIsACapture) {
  const OccupancyGrid grid = FreeGrid();
  const Scenario s = TwoRobots({1.0, 1.0, 0.0}, {2.0, 1.0, 0.0});
  Simulation sim(s, grid, 1);
  for (int k = 0; k < 100 && !sim.state().over(); ++k) sim.Step({{1.0, 1.0}, {0.0, 0.0}});
  EXPECT_EQ(sim.state().outcome, Outcome::kPursuerWon);
  // Caught at the first substep of contact: the gap of 0.6952 m closes at 0.762 m/s in < 1 s.
  EXPECT_LE(sim.elapsed_s(), 1.0);
  EXPECT_TRUE(TrianglesIntersect(sim.world().robot(0).footprint, sim.world().robot(1).footprint));
}

TEST(Episode, ReachingTheGoalWinsForTheEvader) {
  const OccupancyGrid grid = FreeGrid();
  Scenario s = TwoRobots({1.0, 6.0, 0.0}, {1.0, 1.0, kPi / 2});
  s.goal.position = Vec2(1.0, 3.0);
  Simulation sim(s, grid, 1);
  for (int k = 0; k < 200 && !sim.state().over(); ++k) sim.Step({{0.0, 0.0}, {1.0, 1.0}});
  EXPECT_EQ(sim.state().outcome, Outcome::kEvaderWon);
  EXPECT_LE(sim.rules().EvaderGoalDistance(sim.world()), s.goal.radius_m);
  EXPECT_GT(sim.rules().EvaderGoalDistance(sim.world()), s.goal.radius_m - 0.762 * 0.0125 - 1e-9);
}

TEST(Episode, UnderIntentSurviveTheGoalIsNoWinAndTheTimeLimitEndsIt) {
  const OccupancyGrid grid = FreeGrid();
  Scenario s = TwoRobots({1.0, 6.0, 0.0}, {1.0, 1.0, kPi / 2});
  s.goal.position = Vec2(1.0, 3.0);
  s.intent = EvaderIntent::kSurvive;
  s.time_limit_s = 5.0;
  Simulation sim(s, grid, 1);
  for (int k = 0; k < 200 && !sim.state().over(); ++k) sim.Step({{0.0, 0.0}, {1.0, 1.0}});
  EXPECT_EQ(sim.state().outcome, Outcome::kTimeout);  // drove through the goal at t ~ 2.2 s
  EXPECT_NEAR(sim.elapsed_s(), 5.0, 1e-9);
}

TEST(Episode, TimeLimitEndsAsTimeout) {
  const OccupancyGrid grid = FreeGrid();
  Scenario s = TwoRobots({1.0, 6.0, 0.0}, {1.0, 1.0, 0.0});
  s.time_limit_s = 1.0;
  Simulation sim(s, grid, 1);
  int ticks = 0;
  for (; ticks < 100 && !sim.state().over(); ++ticks) sim.Step({{0.0, 0.0}, {0.0, 0.0}});
  EXPECT_EQ(sim.state().outcome, Outcome::kTimeout);
  EXPECT_EQ(ticks, 20);
  pe::world_state_t truth;
  sim.FillTruth(truth);
  EXPECT_EQ(truth.tick, 19);
  EXPECT_EQ(truth.utime, 1000000);
}

}  // namespace
}  // namespace pe::sim
