#include "agent/reactive/obstacle_avoidance.hpp"

#include <gtest/gtest.h>

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;
const DriveGeometry kGeom{12 * kIn, 30 * kIn};
constexpr double kTickS = 0.05;

std::array<RangeReading, 3> Ranges(double ctr, double left, double right) {
  return {{{0.0, ctr, 12 * kIn}, {DegToRad(45), left, 18 * kIn}, {DegToRad(-45), right, 18 * kIn}}};
}

// The heading change per tick that the wheel command gives [deg].
double TurnDegPerTick(const WheelSpeeds& w) {
  return RadToDeg(WheelsToTwist(w, kGeom).omega_rps * kTickS);
}

TEST(ObstacleAvoidance, NothingNearLeavesTheCommandAlone) {
  const WheelSpeeds desired{0.7, 0.9};
  const AvoidanceResult r =
      AvoidObstacles(Ranges(12 * kIn, 18 * kIn, 18 * kIn), desired, kGeom, kTickS);
  EXPECT_FALSE(r.overridden);
  EXPECT_EQ(r.wheels, desired);
}

TEST(ObstacleAvoidance, CentreBlockedStopsForwardMotion) {
  const AvoidanceResult r =
      AvoidObstacles(Ranges(6 * kIn, 18 * kIn, 18 * kIn), {1.0, 1.0}, kGeom, kTickS);
  EXPECT_TRUE(r.centre_blocked);
  EXPECT_NEAR(r.wheels.left + r.wheels.right, 0.0, 1e-12);  // no forward speed
  // Both sides clear: our addition turns (towards the left on a tie) by (R/d)*2 = 4 degrees.
  EXPECT_NEAR(TurnDegPerTick(r.wheels), 4.0, 1e-9);
}

TEST(ObstacleAvoidance, CentreBlockedWithClearSidesKeepsTheDesiredTurnDirection) {
  // The path follower was turning right: the stopped robot turns right on the spot.
  const AvoidanceResult r =
      AvoidObstacles(Ranges(6 * kIn, 18 * kIn, 18 * kIn), {1.0, 0.8}, kGeom, kTickS);
  EXPECT_NEAR(TurnDegPerTick(r.wheels), -4.0, 1e-9);
  EXPECT_NEAR(r.wheels.left + r.wheels.right, 0.0, 1e-12);
}

TEST(ObstacleAvoidance, LeftCloserTurnsRightByThePapersFormula) {
  // d_left = 6 in of R_left = 18 in: turnLeft = (18/6)*2 = 6 degrees; right clear.
  const AvoidanceResult r =
      AvoidObstacles(Ranges(12 * kIn, 6 * kIn, 18 * kIn), {1.0, 1.0}, kGeom, kTickS);
  EXPECT_TRUE(r.overridden);
  EXPECT_FALSE(r.centre_blocked);
  EXPECT_NEAR(r.turn_deg, -6.0, 1e-12);
  EXPECT_NEAR(TurnDegPerTick(r.wheels), -6.0, 1e-9);
  EXPECT_GT(r.wheels.left, r.wheels.right);  // "increase left motor speed"
}

TEST(ObstacleAvoidance, RightCloserTurnsLeftAndTheCloserSideWins) {
  // Both sides near: right at 9 in (turnRight = 4), left at 12 in (turnLeft = 3): turn left by 4.
  const AvoidanceResult r =
      AvoidObstacles(Ranges(12 * kIn, 12 * kIn, 9 * kIn), {0.5, 0.5}, kGeom, kTickS);
  EXPECT_NEAR(r.turn_deg, 4.0, 1e-12);
  EXPECT_NEAR(TurnDegPerTick(r.wheels), 4.0, 1e-9);
  EXPECT_NEAR((r.wheels.left + r.wheels.right) / 2.0, 0.5, 1e-12);  // forward speed kept
}

TEST(ObstacleAvoidance, ATurnInPlaceIsNotTurnedBack) {
  // The path follower spins left towards its path with a wall close on the left: Algorithm 2
  // turning it right each tick, and the follower left again, would hold it there for good.
  const WheelSpeeds spin_left{-0.6, 0.6};
  const AvoidanceResult r =
      AvoidObstacles(Ranges(6 * kIn, 6 * kIn, 18 * kIn), spin_left, kGeom, kTickS);
  EXPECT_FALSE(r.overridden);
  EXPECT_EQ(r.wheels, spin_left);
  // With any forward speed the rules apply as before.
  const AvoidanceResult moving =
      AvoidObstacles(Ranges(12 * kIn, 6 * kIn, 18 * kIn), {0.5, 0.7}, kGeom, kTickS);
  EXPECT_TRUE(moving.overridden);
  EXPECT_NEAR(moving.turn_deg, -6.0, 1e-12);
}

TEST(ObstacleAvoidance, OutputsStayNormalisedAndZeroReadingsAreIgnored) {
  const AvoidanceResult r =
      AvoidObstacles(Ranges(0.0, 0.5 * kIn, 18 * kIn), {1.0, 1.0}, kGeom, kTickS);
  EXPECT_FALSE(r.centre_blocked);  // d_ctr = 0 is not a reading (paper: d_ctr > 0)
  EXPECT_LE(std::abs(r.wheels.left), 1.0);
  EXPECT_LE(std::abs(r.wheels.right), 1.0);
  EXPECT_EQ(Algorithm2TurnDeg(0.0, 1.0), 0.0);
  EXPECT_EQ(Algorithm2TurnDeg(1.0, 1.0), 0.0);  // only when d < R
  EXPECT_DOUBLE_EQ(Algorithm2TurnDeg(0.25, 1.0), 8.0);
}

}  // namespace
}  // namespace pe::agent
