#include <gtest/gtest.h>

#include "agent/reactive/pure_pursuit.hpp"
#include "agent/state.hpp"
#include "agent/tasks/motor_control_task.hpp"
#include "agent/tasks/stuck_detector.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"
#include "test_world.hpp"

namespace pe::agent {
namespace {

constexpr double kIn = kMetresPerInch;
const DriveGeometry kGeom{12 * kIn, 30 * kIn};

TEST(PurePursuit, TurnsTowardsThePath) {
  const Pose2 pose{0, 0, 0};
  // Path ahead and to the left: a left (counter-clockwise) turn while driving forward.
  const Twist left = PurePursuit(pose, {{1.0, 0.3}, {2.0, 0.6}}, 0.6, kGeom);
  EXPECT_GT(left.v_mps, 0.0);
  EXPECT_GT(left.omega_rps, 0.0);
  const Twist right = PurePursuit(pose, {{1.0, -0.3}, {2.0, -0.6}}, 0.6, kGeom);
  EXPECT_LT(right.omega_rps, 0.0);
  // Straight ahead: no turn.
  EXPECT_NEAR(PurePursuit(pose, {{1.0, 0.0}, {3.0, 0.0}}, 0.6, kGeom).omega_rps, 0.0, 1e-12);
  // Behind: turn in place.
  const Twist back = PurePursuit(pose, {{-1.0, 0.1}}, 0.6, kGeom);
  EXPECT_EQ(back.v_mps, 0.0);
  EXPECT_GT(back.omega_rps, 0.0);
}

TEST(PurePursuit, CarrotIsOneLookaheadAlongThePath) {
  const std::vector<Vec2> path{{0, 0}, {1, 0}, {1, 1}};
  const Vec2 c = CarrotPoint({0.8, 0.05}, path, 0.5);
  EXPECT_NEAR(c.x(), 1.0, 1e-12);
  EXPECT_NEAR(c.y(), 0.3, 1e-12);
  EXPECT_EQ(CarrotPoint({0.8, 0.05}, path, 10.0), Vec2(1, 1));  // beyond the end: the last knot
}

AgentState StateAt(const AgentConfig& c, const Pose2& pose, std::int64_t tick) {
  AgentState s;
  s.frame = fake::MakeFrame(c, fake::EmptyWorld(c), pose, tick);
  s.now_s = s.frame.now_s();
  s.pose = pose;
  return s;
}

TEST(MotorControl, FollowsThePlannersPathRatherThanTheGoal) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  MotorControlTask task(c, 0.05);
  AgentState s = StateAt(c, {3.0, 3.0, 0.0}, 0);
  s.behaviour.goal = Vec2(3.0, 1.0);               // to the right
  s.path = PlannedPath{{{4.0, 3.5}, {5.0, 4.0}}};  // to the left
  task.Run(s);
  EXPECT_GT(s.wheels.right, s.wheels.left);
  s.path.reset();
  task.Run(s);
  EXPECT_LT(s.wheels.right, s.wheels.left);  // no path: steer to the goal
}

TEST(MotorControl, OutputsAreNormalisedForAnyGoal) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  MotorControlTask task(c, 0.05);
  for (int i = 0; i < 64; ++i) {
    AgentState s = StateAt(c, {7.0, 7.0, 0.1 * i}, i);
    s.behaviour.goal = Vec2(7.0 + std::cos(i), 7.0 + std::sin(2.0 * i));
    task.Run(s);
    EXPECT_LE(std::abs(s.wheels.left), 1.0);
    EXPECT_LE(std::abs(s.wheels.right), 1.0);
  }
  AgentState none = StateAt(c, {7.0, 7.0, 0.0}, 0);
  task.Run(none);  // no goal, no path: stop
  EXPECT_EQ(none.wheels, WheelSpeeds{});
}

TEST(MotorControl, AlgorithmTwoOverridesThePathNextToAWall) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  fake::TestWorld w = fake::EmptyWorld(c);
  fake::FillBox(w.grid, {120 * kIn, 0}, {130 * kIn, 599 * kIn});  // wall 8 in ahead of the apex
  MotorControlTask task(c, 0.05);
  AgentState s;
  s.pose = {100 * kIn, 300 * kIn, 0.0};
  s.frame = fake::MakeFrame(c, w, s.pose, 0);
  s.behaviour.goal = Vec2(400 * kIn, 300 * kIn);  // straight through the wall
  task.Run(s);
  EXPECT_TRUE(s.avoidance_active);
  EXPECT_LE(s.wheels.left + s.wheels.right, 1e-12);  // no forward motion
}

// A mapped wall beside the path's first straight, in the right range sensor's view: Algorithm 2
// leaves it to the map while the map clears that straight, whether or not the path is blocked
// further on, and reacts to it when the straight itself is blocked.
TEST(MotorControl, AlgorithmTwoLeavesAMappedWallBesideAClearFirstSegmentToTheMap) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  fake::TestWorld w = fake::EmptyWorld(c);
  fake::FillBox(w.grid, {80 * kIn, 280 * kIn}, {200 * kIn, 289 * kIn});  // 11 in below the centre
  const Pose2 pose{100 * kIn, 300 * kIn, 0.0};
  const auto run = [&](bool feasible, int first_blocked_knot) {
    MotorControlTask task(c, 0.05);
    AgentState s;
    s.pose = pose;
    s.frame = fake::MakeFrame(c, w, s.pose, 0);
    s.belief = w.grid;
    s.behaviour.goal = Vec2(300 * kIn, 300 * kIn);
    s.behaviour.avoid_obstacles = true;
    PlannedPath path{{{100 * kIn, 300 * kIn}, {180 * kIn, 300 * kIn}, {180 * kIn, 200 * kIn}}};
    path.feasible = feasible;
    path.first_blocked_knot = first_blocked_knot;
    s.path = path;
    task.Run(s);
    return s;
  };
  const AgentState blocked_at_robot = run(false, 0);
  ASSERT_TRUE(blocked_at_robot.avoidance_active) << "the right sensor must see the wall";
  for (const auto& [feasible, knot] : {std::pair{true, -1}, std::pair{false, 1}}) {
    const AgentState s = run(feasible, knot);
    EXPECT_FALSE(s.avoidance_active) << "feasible " << feasible << ", blocked at knot " << knot;
    EXPECT_GT(s.wheels.left + s.wheels.right, 1.0);  // on along the straight
  }
}

TEST(MotorControl, KeepsTheBodysCornersOffKnownObstacles) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  fake::TestWorld w = fake::EmptyWorld(c);
  // A wall edge just under the rear right corner (facing east, the corner is at y - base/2), which
  // no range sensor sees: a left turn would swing that corner down into it.
  const double top = 111 * c.world.resolution_m;  // upper edge of cell row 110
  fake::FillBox(w.grid, {2.6, top - 0.5 * c.world.resolution_m},
                {2.95, top - 0.5 * c.world.resolution_m});
  const Pose2 pose{3.0, top + 0.004 + c.footprint.base_m / 2.0, 0.0};
  ASSERT_FALSE(TriangleHitsOccupied(w.grid, TriangleVertices(pose, c.footprint)));
  MotorControlTask task(c, 0.05);
  AgentState s;
  s.pose = pose;
  s.frame = fake::MakeFrame(c, w, s.pose, 0);
  s.belief = w.grid;
  s.behaviour.goal = Vec2(3.5, 3.6);  // ahead and to the left
  task.Run(s);
  EXPECT_FALSE(s.avoidance_active);
  EXPECT_GT(s.wheels.left, 0.0);
  EXPECT_DOUBLE_EQ(s.wheels.left, s.wheels.right);  // straight on first, off the edge
  EXPECT_TRUE(s.body_guard_active);
  // With nothing there the same command turns left at once.
  MotorControlTask free_task(c, 0.05);
  AgentState f = s;
  f.belief = fake::EmptyWorld(c).grid;
  free_task.Run(f);
  EXPECT_GT(f.wheels.right, f.wheels.left);
  EXPECT_FALSE(f.body_guard_active);
}

TEST(StuckDetector, FlagsNoProgressWhileTryingToMove) {
  StuckDetector d(3.0, 0.4572);
  for (int i = 0; i <= 60; ++i) d.Update(i * 0.05, {1.0 + 0.001 * i, 1.0}, true);
  EXPECT_TRUE(d.stuck());
  StuckDetector moving(3.0, 0.4572);
  for (int i = 0; i <= 100; ++i) moving.Update(i * 0.05, {1.0 + 0.03 * i, 1.0}, true);
  EXPECT_FALSE(moving.stuck());
  d.Update(3.05, {1.06, 1.0}, false);  // parked is not stuck
  EXPECT_FALSE(d.stuck());
  StuckDetector young(3.0, 0.4572);
  for (int i = 0; i < 40; ++i) young.Update(i * 0.05, {1.0, 1.0}, true);
  EXPECT_FALSE(young.stuck());  // not a whole window yet
}

}  // namespace
}  // namespace pe::agent

namespace pe::agent {
namespace {

TEST(MotorControl, DrivesAReverseFirstSegmentBackwards) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  MotorControlTask task(c, 0.05);
  AgentState s = StateAt(c, {3.0, 3.0, 0.0}, 0);
  s.behaviour.goal = Vec2(2.0, 3.0);
  PlannedPath back{{{3.0, 3.0}, {2.2, 3.05}, {2.0, 3.0}}};
  back.reverse_first = true;
  s.path = back;
  task.Run(s);
  EXPECT_LT(s.wheels.left, 0.0);
  EXPECT_LT(s.wheels.right, 0.0);
  // The same path driven forwards turns round first.
  back.reverse_first = false;
  s.path = back;
  MotorControlTask fresh(c, 0.05);
  fresh.Run(s);
  EXPECT_GT(std::abs(s.wheels.left - s.wheels.right), 0.1);
}

TEST(MotorControl, ADeclaredHoldStandsStill) {
  const AgentConfig c = fake::TestConfig(Role::kEvader, "evader");
  MotorControlTask task(c, 0.05);
  AgentState s = StateAt(c, {3.0, 3.0, 0.0}, 0);
  s.behaviour.goal = Vec2(3.1, 3.1);  // reached, but pure pursuit would still turn to it
  s.path = PlannedPath{{{3.0, 3.0}, {3.1, 3.1}}};
  s.behaviour.hold = true;
  task.Run(s);
  EXPECT_EQ(s.wheels, WheelSpeeds{});
  EXPECT_FALSE(s.stuck);
}

}  // namespace
}  // namespace pe::agent

namespace pe::agent {
namespace {

// A U-turn (the plan turned round at a dead end) restarts the window: driving 1 m into a pocket
// and 1 m back out within 3 s is progress. A plan that keeps turning round on the spot is still
// found stuck within a window of its first restart.
TEST(StuckDetector, AUTurnRestartsTheWindow) {
  StuckDetector d(3.0, 0.4572);
  const auto at = [](double t) {  // 0.6 m/s into the pocket for 1.5 s, then back out
    return Vec2(1.0 + 0.6 * (t <= 1.5 ? t : 3.0 - t), 1.0);
  };
  double t = 0.0;
  for (; t <= 1.5 + 1e-9; t += 0.05) d.Update(t, at(t), true);
  d.Restart(at(t));
  for (; t <= 3.1; t += 0.05) d.Update(t, at(t), true);
  EXPECT_FALSE(d.stuck()) << "the U-turn at 1.5 s started a new window";
  StuckDetector plain(3.0, 0.4572);
  for (double s = 0.0; s <= 3.1; s += 0.05) plain.Update(s, at(s), true);
  EXPECT_TRUE(plain.stuck()) << "without the restart the window spans the U-turn";

  // Turning round every second while standing still: restarts after the first are ignored.
  StuckDetector dither(3.0, 0.4572);
  bool fired = false;
  double fired_s = 0.0;
  for (double s = 0.0; s <= 6.1 && !fired; s += 0.05) {
    if (std::fmod(s + 1e-9, 1.0) < 0.05) dither.Restart({1.0, 1.0});
    fired = dither.Update(s, {1.0, 1.0}, true);
    fired_s = s;
  }
  EXPECT_TRUE(fired);
  EXPECT_LE(fired_s, 3.0 + 1e-9);
}

// Exploring: into a pocket (U-turn at 1.5 s), 0.75 m back out, then a new goal behind (a second
// U-turn at 2.75 s) and on the other way. Each turn follows real progress, so each starts a
// window; counting the second one only once a window had passed fired the walk at 4.5 s.
TEST(StuckDetector, UTurnsWithProgressBetweenAreEachANewAttempt) {
  const auto at = [](double t) {
    if (t <= 1.5) return Vec2(1.0 + 0.6 * t, 1.0);
    if (t <= 2.75) return Vec2(1.9 - 0.6 * (t - 1.5), 1.0);
    return Vec2(1.15 + 0.6 * (t - 2.75), 1.0);
  };
  StuckDetector d(3.0, 0.4572);
  bool fired = false;
  bool turned1 = false, turned2 = false;
  for (double t = 0.0; t <= 6.0; t += 0.05) {
    if (!turned1 && t >= 1.5 - 1e-9) {
      d.Restart(at(t));
      turned1 = true;
    }
    if (!turned2 && t >= 2.75 - 1e-9) {
      d.Restart(at(t));
      turned2 = true;
    }
    fired = fired || d.Update(t, at(t), true);
  }
  EXPECT_FALSE(fired);
  // The same motion without the second restart: the window from 1.5 s to 4.5 s nets 0.3 m.
  StuckDetector once(3.0, 0.4572);
  bool once_fired = false;
  bool restarted = false;
  for (double t = 0.0; t <= 6.0; t += 0.05) {
    if (!restarted && t >= 1.5 - 1e-9) {
      once.Restart(at(t));
      restarted = true;
    }
    once_fired = once_fired || once.Update(t, at(t), true);
  }
  EXPECT_TRUE(once_fired);
}

}  // namespace
}  // namespace pe::agent

namespace pe::agent {
namespace {

// A slot 0.4 m wide (the 12 in base fits with 5 cm to spare on each side) opening into a room, and
// the planner's kind of path out of it: straight out to a knot just past the mouth, a turn in
// place there, on at right angles. Pure pursuit aims one lookahead along the path: a carrot past
// the knot starts the turn while the body is still in the slot.
struct Slot {
  OccupancyGrid grid{200, 200, 0.025, Vec2::Zero(), Cell::kOccupied};
  std::vector<Vec2> path{{0.8, 1.0}, {1.6, 1.0}, {1.6, 3.0}};
  Slot() {
    for (int iy = 0; iy < grid.height(); ++iy) {
      for (int ix = 0; ix < grid.width(); ++ix) {
        const Vec2 q = grid.CellCenter(ix, iy);
        const bool slot = q.x() > 0.3 && q.x() <= 1.4 && std::abs(q.y() - 1.0) < 0.2;
        const bool room = q.x() > 1.4 && q.x() < 4.5 && q.y() > 0.2 && q.y() < 4.5;
        if (slot || room) grid.Set(ix, iy, Cell::kFree);
      }
    }
  }
  // Drives the path by pure pursuit (exact arcs at 20 Hz); true when the robot got to the end
  // without the body touching a wall.
  bool Drive(double lookahead_m, const AgentConfig& c) const {
    const DriveGeometry g{c.footprint.base_m, c.max_wheel_speed_mps};
    Pose2 pose{path.front().x(), path.front().y(), 0.0};
    constexpr double kDtS = 0.05;
    for (int k = 0; k < 600; ++k) {
      if ((pose.position() - path.back()).norm() < 0.1) return true;
      const Twist t = PurePursuit(pose, path, lookahead_m, g);
      const double mid = pose.theta + 0.5 * t.omega_rps * kDtS;
      pose = {pose.x + t.v_mps * kDtS * std::cos(mid), pose.y + t.v_mps * kDtS * std::sin(mid),
              WrapAngle(pose.theta + t.omega_rps * kDtS)};
      if (TriangleHitsOccupied(grid, TriangleVertices(pose, c.footprint))) return false;
    }
    return false;
  }
};

TEST(PurePursuit, TheDefaultLookaheadLeavesATightSlotWithoutTouchingItsWalls) {
  const Slot slot;
  for (const Role role : {Role::kPursuer, Role::kEvader}) {
    const AgentConfig c = fake::TestConfig(role, role == Role::kPursuer ? "pursuer" : "evader");
    EXPECT_TRUE(slot.Drive(c.control.lookahead_m, c)) << "lookahead " << c.control.lookahead_m;
    EXPECT_FALSE(slot.Drive(24 * kIn, c)) << "the first default, 24 in, turned inside the slot";
  }
}

}  // namespace
}  // namespace pe::agent
