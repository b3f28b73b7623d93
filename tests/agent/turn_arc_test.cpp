#include "agent/reactive/turn_arc.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "agent/state.hpp"
#include "agent/tasks/motor_control_task.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"
#include "common/stall_meter.hpp"
#include "simulator/kinematics.hpp"
#include "test_world.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;

TEST(TurnArc, TheOuterWheelRunsAtFullSpeedAndTheCentreLiesRadiusToTheSide) {
  const DriveGeometry g{12 * kIn, 30 * kIn};
  for (const int side : {1, -1}) {
    const Twist t = ArcTurnTwist(side, 0.12, g);
    EXPECT_GT(t.v_mps, 0.0);
    EXPECT_NEAR(t.v_mps / std::abs(t.omega_rps), 0.12, 1e-12);
    EXPECT_EQ(t.omega_rps > 0.0, side > 0);
    const WheelSpeeds w = TwistToWheels(t, g);
    EXPECT_NEAR(std::max(std::abs(w.left), std::abs(w.right)), 1.0, 1e-12);
  }
}

TEST(TurnArc, ClearOnlyWhereTheSweepHoldsNoKnownObstacle) {
  const AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  fake::TestWorld w = fake::EmptyWorld(c);
  const Pose2 pose{3.0, 3.0, 0.0};  // facing +x; left is +y
  EXPECT_TRUE(ArcTurnClear(w.grid, pose, c.footprint, 1, 0.12));
  EXPECT_TRUE(ArcTurnClear(w.grid, pose, c.footprint, -1, 0.12));
  // A wall 0.4 m to the left: inside the left turn's sweep (0.12 m + about 0.33 m), outside the
  // right turn's (about 0.21 m to the left of the pose).
  fake::FillBox(w.grid, {2.0, 3.4}, {4.0, 3.5});
  EXPECT_FALSE(ArcTurnClear(w.grid, pose, c.footprint, 1, 0.12));
  EXPECT_TRUE(ArcTurnClear(w.grid, pose, c.footprint, -1, 0.12));
  // Off the grid counts as an obstacle; an empty belief leaves no room known.
  EXPECT_FALSE(ArcTurnClear(w.grid, {0.3, 3.0, 0.0}, c.footprint, -1, 0.12));
  EXPECT_FALSE(ArcTurnClear(OccupancyGrid{}, pose, c.footprint, -1, 0.12));
}

// The robot drives along +x for 1 s, then the path turns round behind it (a dead end ahead).
// Motor control runs in closed loop on the simulator's kinematics, the pose fed to #14's stall
// meter.
struct TurnRound {
  double stalled_s = 0.0;
  double final_heading_rad = 0.0;
  bool moved_while_turning = false;
};

TurnRound TurnRoundIn(const fake::TestWorld& w, const AgentConfig& c) {
  const double period_s = 0.05;
  MotorControlTask task(c, period_s);
  const DriveGeometry g{c.footprint.base_m, c.max_wheel_speed_mps};
  StallMeter meter(c.max_wheel_speed_mps);
  AgentState s;
  s.belief = w.grid;
  s.pose = {1.0, 3.0, 0.0};
  const PlannedPath ahead{{{1.0, 3.0}, {10.0, 3.0}}};
  const PlannedPath back{{{2.0, 3.0}, {0.5, 3.0}}};
  TurnRound out;
  for (int tick = 0; tick <= 70; ++tick) {  // 1 s ahead, 2.5 s back
    s.frame = fake::MakeFrame(c, w, s.pose, tick);
    s.now_s = s.frame.now_s();
    s.path = tick < 20 ? ahead : back;
    task.Run(s);
    meter.Add(s.now_s, s.pose.position());
    const Twist t = WheelsToTwist(s.wheels, g);
    if (tick >= 20 && std::abs(WrapAngle(s.pose.theta)) < kPi / 2 && std::abs(t.omega_rps) > 0.5 &&
        t.v_mps > 0.1) {
      out.moved_while_turning = true;
    }
    // The simulator's own plant: saturated wheels, exact arcs.
    s.pose = sim::IntegrateDiffDrive(
        s.pose, sim::Saturate({s.wheels.left, s.wheels.right}, c.max_wheel_speed_mps),
        c.footprint.base_m, period_s);
  }
  out.stalled_s = meter.stalled_s();
  out.final_heading_rad = s.pose.theta;
  return out;
}

TEST(MotorControl, TurnsRoundOnAnArcWithoutStallingWhereThereIsRoom) {
  const AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  const fake::TestWorld open = fake::EmptyWorld(c);
  const TurnRound arc = TurnRoundIn(open, c);
  EXPECT_TRUE(arc.moved_while_turning);
  EXPECT_EQ(arc.stalled_s, 0.0);
  EXPECT_GT(std::abs(arc.final_heading_rad), 0.8 * kPi) << "it turned round onto the path";
  // Turning round on the spot stalls by the metric, so the test above can fail.
  AgentConfig in_place = c;
  in_place.control.turn_radius_m = 0.0;
  in_place.control.tight_turn_radius_m = 0.0;
  const TurnRound spin = TurnRoundIn(open, in_place);
  EXPECT_FALSE(spin.moved_while_turning);
  EXPECT_GT(spin.stalled_s, 0.5);
  EXPECT_GT(std::abs(spin.final_heading_rad), 0.8 * kPi);
}

// A corridor 0.7 m wide, the robot 0.45 m from its left wall and 0.25 m from its right one: the
// 0.12 m arc has no room either way, the tighter 0.10 m one has room to the left.
TEST(MotorControl, TakesTheTighterArcWhereOnlyItHasRoom) {
  const AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  fake::TestWorld corridor = fake::EmptyWorld(c);
  fake::FillBox(corridor.grid, {0.0, 3.45}, {3.0, 3.6});
  fake::FillBox(corridor.grid, {0.0, 2.6}, {3.0, 2.75});
  const Pose2 pose{2.0, 3.0, 0.0};
  ASSERT_FALSE(ArcTurnClear(corridor.grid, pose, c.footprint, 1, c.control.turn_radius_m));
  ASSERT_FALSE(ArcTurnClear(corridor.grid, pose, c.footprint, -1, c.control.turn_radius_m));
  ASSERT_TRUE(ArcTurnClear(corridor.grid, pose, c.footprint, 1, c.control.tight_turn_radius_m));
  AgentConfig no_tight = c;
  no_tight.control.tight_turn_radius_m = 0.0;
  const TurnRound tight = TurnRoundIn(corridor, c);
  EXPECT_TRUE(tight.moved_while_turning);
  EXPECT_EQ(tight.stalled_s, 0.0);
  EXPECT_FALSE(TurnRoundIn(corridor, no_tight).moved_while_turning);
}

TEST(MotorControl, TurnsRoundOnTheSpotWhereTheArcWouldSweepAMappedWall) {
  const AgentConfig c = fake::TestConfig(Role::kPursuer, "pursuer");
  fake::TestWorld corridor = fake::EmptyWorld(c);  // 0.64 m wide: room to spin, not to arc
  fake::FillBox(corridor.grid, {0.0, 3.32}, {3.0, 3.5});
  fake::FillBox(corridor.grid, {0.0, 2.5}, {3.0, 2.68});
  const TurnRound t = TurnRoundIn(corridor, c);
  EXPECT_FALSE(t.moved_while_turning);
  EXPECT_GT(std::abs(t.final_heading_rad), 0.8 * kPi);
}

}  // namespace
}  // namespace pe::agent
