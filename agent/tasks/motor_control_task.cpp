#include "agent/tasks/motor_control_task.hpp"

#include <cmath>

#include "agent/reactive/obstacle_avoidance.hpp"
#include "agent/reactive/pure_pursuit.hpp"
#include "agent/state.hpp"

namespace pe::agent {
namespace {

// The random walk holds a heading for 1-3 s of sensor time, then draws a new one.
constexpr double kWalkMinHoldS = 1.0;
constexpr double kWalkMaxHoldS = 3.0;
// Seed offset so that the motor task's stream differs from other seeded parts.
constexpr std::uint64_t kSeedSalt = 0x6d6f746f72ULL;

}  // namespace

MotorControlTask::MotorControlTask(const AgentConfig& config, double period_s)
    : geometry_{config.footprint.base_m, config.max_wheel_speed_mps},
      period_s_(period_s),
      lookahead_m_(config.control.lookahead_m),
      stuck_(config.control.stuck_window_s, config.control.stuck_distance_m),
      rng_(config.seed ^ kSeedSalt) {}

Twist MotorControlTask::RandomWalk(const AgentState& state) {
  if (state.now_s >= walk_change_s_) {
    std::uniform_real_distribution<double> turn(-kPi, kPi);
    std::uniform_real_distribution<double> hold(kWalkMinHoldS, kWalkMaxHoldS);
    walk_heading_rad_ = WrapAngle(state.pose.theta + turn(rng_));
    walk_change_s_ = state.now_s + hold(rng_);
  }
  return SteerToHeading(state.pose, walk_heading_rad_, geometry_);
}

void MotorControlTask::Run(AgentState& state) {
  const BehaviourDecision& b = state.behaviour;
  WheelSpeeds desired;
  if (b.open_loop) {
    desired = ClampKeepTurn(*b.open_loop);
  } else if (b.random_walk) {
    desired = TwistToWheels(RandomWalk(state), geometry_);
  } else if (state.path && !state.path->knots.empty()) {
    desired = TwistToWheels(PurePursuit(state.pose, state.path->knots, lookahead_m_, geometry_),
                            geometry_);
  } else if (b.goal) {
    desired = TwistToWheels(PurePursuit(state.pose, {*b.goal}, lookahead_m_, geometry_), geometry_);
  }
  if (!b.random_walk) walk_change_s_ = -1.0;  // a new walk starts with a fresh heading

  WheelSpeeds out = desired;
  state.avoidance_active = false;
  if (b.avoid_obstacles) {
    const AvoidanceResult r = AvoidObstacles(state.frame.ranges, desired, geometry_, period_s_);
    out = r.wheels;
    state.avoidance_active = r.overridden;
  }
  state.wheels = out;

  const double turn = WheelsToTwist(out, geometry_).omega_rps;
  if (have_last_turn_) {
    state.max_turn_rate_jump_rps =
        std::max(state.max_turn_rate_jump_rps, std::abs(turn - state.turn_rate_cmd_rps));
  }
  have_last_turn_ = true;
  state.turn_rate_cmd_rps = turn;

  // Trying to move: any wheel commanded, turning in place included (pure pursuit spinning towards
  // the goal while Algorithm 2 turns it back away is a livelock the random walk must break).
  const bool trying = std::abs(desired.left) + std::abs(desired.right) > 0.05;
  state.stuck = stuck_.Update(state.now_s, state.pose.position(), trying);
}

}  // namespace pe::agent
