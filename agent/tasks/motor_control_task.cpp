#include "agent/tasks/motor_control_task.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "agent/reactive/body_guard.hpp"
#include "agent/reactive/known_obstacles.hpp"
#include "agent/reactive/obstacle_avoidance.hpp"
#include "agent/reactive/pure_pursuit.hpp"
#include "agent/state.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {
namespace {

// Seed offset so that the motor task's stream differs from other seeded parts.
constexpr std::uint64_t kSeedSalt = 0x6d6f746f72ULL;
// A plan whose first heading swings by more than this between ticks has turned round.
constexpr double kTurnedRoundRad = 2.0 * kPi / 3.0;

}  // namespace

MotorControlTask::MotorControlTask(const AgentConfig& config, double period_s)
    : geometry_{config.footprint.base_m, config.max_wheel_speed_mps},
      footprint_(config.footprint),
      period_s_(period_s),
      lookahead_m_(config.control.lookahead_m),
      max_turn_step_rps_(config.control.turn_accel_rps2 * period_s),
      stuck_(config.control.stuck_window_s, config.control.stuck_distance_m),
      walk_(geometry_, config.seed ^ kSeedSalt),
      blocked_reflex_(config.control.blocked_reflex) {}

void MotorControlTask::Run(AgentState& state) {
  walk_.RecordTrail(state.pose.position());
  const BehaviourDecision& b = state.behaviour;
  WheelSpeeds desired;
  std::optional<WheelSpeeds> intent;  // path following before the slew limit
  bool following = false;
  bool reversing = false;  // the path's first segment, driven backwards
  if (b.open_loop) {
    desired = ClampKeepTurn(*b.open_loop);
  } else if (b.random_walk) {
    desired = TwistToWheels(walk_.Step(state.pose, state.now_s), geometry_);
  } else if (b.hold) {
    // A declared hold (the evader waiting at its hiding point) stands still: following the path
    // on to a goal it already stands at spun it on the spot until the stuck detector fired.
    desired = WheelSpeeds{};
  } else if ((state.path && !state.path->knots.empty()) || b.goal) {
    const bool on_path = state.path && !state.path->knots.empty();
    reversing = on_path && state.path->reverse_first && state.path->knots.size() >= 2;
    Twist t = reversing ? ReversePursuit(state.pose, state.path->knots[1], geometry_)
              : on_path ? PurePursuit(state.pose, state.path->knots, lookahead_m_, geometry_)
                        : PurePursuit(state.pose, {*b.goal}, lookahead_m_, geometry_);
    intent = TwistToWheels(t, geometry_);
    if (have_last_turn_) {
      // Slew-limit the turn rate from the last command actually sent; forward speed is scaled
      // with it so the arc's curvature stays the one pure pursuit asked for.
      const double last = state.turn_rate_cmd_rps;
      const double limited =
          std::clamp(t.omega_rps, last - max_turn_step_rps_, last + max_turn_step_rps_);
      if (std::abs(t.omega_rps) > 1e-9 && std::abs(limited) < std::abs(t.omega_rps) &&
          limited * t.omega_rps > 0.0) {
        t.v_mps *= limited / t.omega_rps;
      }
      t.omega_rps = limited;
    }
    desired = TwistToWheels(t, geometry_);
    following = true;
  }
  if (!b.random_walk) walk_.Reset();  // a new walk starts with a fresh heading

  WheelSpeeds out = desired;
  state.avoidance_active = false;
  // Backing off or driving the path's first segment backwards: the front range sensors say nothing
  // about a reverse move.
  if (b.avoid_obstacles && !(b.random_walk && walk_.backing_up()) && !reversing) {
    // Following a feasible path, Algorithm 2 reacts only to what the map does not explain.
    const bool on_feasible_path = following && state.path && state.path->feasible;
    const AvoidanceResult r = AvoidObstacles(
        on_feasible_path
            ? UnexplainedReadings(state.frame.ranges, state.pose, footprint_, state.belief)
            : state.frame.ranges,
        desired, geometry_, period_s_);
    out = r.wheels;
    state.avoidance_active = r.overridden;
  }
  const WheelSpeeds guarded =
      b.open_loop ? out
                  : GuardBody(state.belief, state.pose, footprint_, geometry_, period_s_, out);
  state.body_guard_active = !(guarded == out);
  out = guarded;
  if (!b.open_loop && blocked_reflex_) out = reflex_.Step(state.now_s, state.pose, out);
  state.blocked_reflex_active = reflex_.active();
  state.wheels = out;

  const double turn = WheelsToTwist(out, geometry_).omega_rps;
  // The path's own smoothness: reactive overrides (Algorithm 2, the body guard) are left out.
  const bool path_tick = following && !state.avoidance_active && !state.body_guard_active &&
                         !state.blocked_reflex_active;
  if (have_last_turn_) {
    const double jump = std::abs(turn - state.turn_rate_cmd_rps);
    state.max_turn_rate_jump_rps = std::max(state.max_turn_rate_jump_rps, jump);
    if (path_tick && last_was_path_) {
      state.max_path_turn_rate_jump_rps = std::max(state.max_path_turn_rate_jump_rps, jump);
    }
  }
  have_last_turn_ = true;
  last_was_path_ = path_tick;
  state.turn_rate_cmd_rps = turn;

  // Trying to move: any wheel commanded, turning in place included (pure pursuit spinning towards
  // the goal while Algorithm 2 turns it back away is a livelock the random walk must break).
  // The intent counts, not the slew-limited command: a limited spin must still look like trying.
  // A random walk is not trying: it clears the window, so that following the path afterwards gets
  // a whole window of its own (a window spanning the walk found "no progress" at once whenever
  // the walk had stayed in a pocket, and started walk after walk there).
  // A plan that turned round (its first heading swung by more than kTurnedRoundRad since the last
  // tick) is a new attempt: the robot found a dead end ahead and sets off back.
  if (following && state.path && state.path->knots.size() >= 2) {
    const Vec2 d = state.path->knots[1] - state.path->knots[0];
    const double heading = std::atan2(d.y(), d.x());
    if (have_path_heading_ && std::abs(WrapAngle(heading - path_heading_rad_)) > kTurnedRoundRad) {
      stuck_.Restart(state.pose.position());
    }
    path_heading_rad_ = heading;
    have_path_heading_ = true;
  } else {
    have_path_heading_ = false;
  }
  const WheelSpeeds& want = intent ? *intent : desired;
  const bool trying = !b.random_walk && std::abs(want.left) + std::abs(want.right) > 0.05;
  state.stuck = stuck_.Update(state.now_s, state.pose.position(), trying);
}

}  // namespace pe::agent
