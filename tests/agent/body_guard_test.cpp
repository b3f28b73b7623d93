#include "agent/reactive/body_guard.hpp"

#include <gtest/gtest.h>

#include "test_world.hpp"

namespace pe::agent {
namespace {

TEST(BodyGuard, ABlockedTurnInPlaceBacksOffInsteadOfStandingStill) {
  const AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  const DriveGeometry g{c.footprint.base_m, c.max_wheel_speed_mps};
  fake::TestWorld w = fake::EmptyWorld(c);
  // Facing east; a wall cell just above the apex: turning left swings the apex into it.
  const Pose2 pose{3.0, 3.0, 0.0};
  const Vec2 apex = TriangleVertices(pose, c.footprint)[0];
  const double res = c.world.resolution_m;
  fake::FillBox(w.grid, apex + Vec2(-0.5 * res, 1.5 * res), apex + Vec2(0.5 * res, 2.0 * res));
  ASSERT_FALSE(TriangleHitsOccupied(w.grid, TriangleVertices(pose, c.footprint)));
  const WheelSpeeds spin_left = TwistToWheels({0.0, 4.0}, g);
  const WheelSpeeds out = GuardBody(w.grid, pose, c.footprint, g, 0.05, spin_left);
  const Twist t = WheelsToTwist(out, g);
  // Not the frozen zero command: straight back, away from the wall.
  EXPECT_LT(t.v_mps, 0.0);
  EXPECT_NEAR(t.omega_rps, 0.0, 1e-9);
  // A free turn in place is left alone.
  const fake::TestWorld open = fake::EmptyWorld(c);
  EXPECT_EQ(GuardBody(open.grid, pose, c.footprint, g, 0.05, spin_left), spin_left);
}

}  // namespace
}  // namespace pe::agent
