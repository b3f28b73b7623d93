// The scripted line policy (issue 4's "line" evader): straight legs at full speed that bounce off
// walls, closed loop with the firmware (Algorithm 2 included) on a hand-made world.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/diff_drive.hpp"
#include "agent/firmware.hpp"
#include "agent/policies/policy.hpp"
#include "tests/agent/test_world.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;

TEST(LinePolicy, MirrorsOffAWallAndOutOfACorner) {
  OccupancyGrid g(600, 600, kIn, Vec2::Zero(), Cell::kFree);
  fake::FillBox(g, {590 * kIn, 0}, {599 * kIn, 599 * kIn});  // a wall on the right
  const std::optional<Vec2> n = ObstacleNormal(g, {570 * kIn, 300 * kIn}, 1.0);
  ASSERT_TRUE(n);
  EXPECT_NEAR(n->x(), -1.0, 1e-6);
  const Vec2 in(std::cos(DegToRad(30)), std::sin(DegToRad(30)));
  const Vec2 out = Mirror(in, *n);
  EXPECT_NEAR(RadToDeg(std::atan2(out.y(), out.x())), 150.0, 1.0);

  fake::FillBox(g, {0, 590 * kIn}, {599 * kIn, 599 * kIn});  // and one on top: a corner
  const std::optional<Vec2> c = ObstacleNormal(g, {570 * kIn, 570 * kIn}, 1.0);
  ASSERT_TRUE(c);
  EXPECT_NEAR(RadToDeg(std::atan2(c->y(), c->x())), -135.0, 1.0);  // the corner's bisector
  EXPECT_FALSE(ObstacleNormal(g, {300 * kIn, 300 * kIn}, 1.0));    // nothing near
}

// Drives the firmware's wheel commands with unicycle kinematics; a move that would overlap a wall
// is not made (the robot stands), as a blocked robot in the simulator.
struct LineRun {
  AgentConfig config = fake::TestConfig(Role::kEvader, "evader");
  fake::TestWorld world = fake::EmptyWorld(config);
  Firmware fw{config, Policy::kLine};
  Pose2 pose;
  double t_s = 0.0;
  int tick = 0;

  void Step() {
    const double dt = 1.0 / config.timing.tick_hz;
    const WheelSpeeds w = fw.Step(fake::MakeFrame(config, world, pose, tick++)).wheels;
    const DriveGeometry geo{config.footprint.base_m, config.max_wheel_speed_mps};
    const Twist tw = WheelsToTwist(w, geo);
    Pose2 next = pose;
    next.theta = WrapAngle(pose.theta + tw.omega_rps * dt);
    next.x += tw.v_mps * dt * std::cos(pose.theta);
    next.y += tw.v_mps * dt * std::sin(pose.theta);
    if (!TriangleHitsOccupied(world.grid, TriangleVertices(next, config.footprint))) pose = next;
    t_s += dt;
  }
};

// The issue-4 episode's trap: heading into a corner at full speed. Algorithm 2 alone stopped the
// robot there and turned it left and right in turn for ever.
TEST(LinePolicy, LeavesACornerAndKeepsMoving) {
  LineRun run;
  run.pose = {560 * kIn, 560 * kIn, DegToRad(10)};
  const Vec2 corner(600 * kIn, 600 * kIn);
  double farthest_m = 0.0;
  double window_path_m = 0.0;  // distance driven in the current 3 s window
  double window_t_s = 0.0;
  double least_window_m = 1e9;
  while (run.t_s < 60.0) {
    const Vec2 before = run.pose.position();
    run.Step();
    farthest_m = std::max(farthest_m, (run.pose.position() - corner).norm());
    window_path_m += (run.pose.position() - before).norm();
    if (run.t_s - window_t_s >= 3.0) {
      least_window_m = std::min(least_window_m, window_path_m);
      window_path_m = 0.0;
      window_t_s = run.t_s;
    }
  }
  EXPECT_GT(farthest_m, 300 * kIn);       // out into the room, not along the corner's walls
  EXPECT_GT(least_window_m, 18.0 * kIn);  // drives a robot length or more in every 3 s
}

// Bouncing, not sliding: after meeting the right wall at 30 degrees, the next leg heads back
// into the room at about 150 degrees.
TEST(LinePolicy, BouncesOffAWallLikeAMirror) {
  LineRun run;
  run.pose = {480 * kIn, 200 * kIn, DegToRad(30)};
  bool turned = false;
  while (run.t_s < 8.0) {
    run.Step();
    if (run.pose.position().x() < 480 * kIn && run.pose.position().y() > 250 * kIn) {
      turned = true;
      break;
    }
  }
  ASSERT_TRUE(turned) << "did not come back into the room";
  for (int k = 0; k < 10; ++k) run.Step();  // on the new leg
  EXPECT_NEAR(RadToDeg(run.pose.theta), 150.0, 15.0);
}

}  // namespace
}  // namespace pe::agent
