#include "agent/tasks/motor_control_task.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "agent/reactive/body_guard.hpp"
#include "agent/reactive/known_obstacles.hpp"
#include "agent/reactive/obstacle_avoidance.hpp"
#include "agent/reactive/pure_pursuit.hpp"
#include "agent/reactive/turn_arc.hpp"
#include "agent/state.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {
namespace {

// Seed offset so that the motor task's stream differs from other seeded parts.
constexpr std::uint64_t kSeedSalt = 0x6d6f746f72ULL;
// Steering more than this off the direction of travel is turning round ...
constexpr double kTurnedRoundRad = 2.0 * kPi / 3.0;
// ... the direction taken over this much of the trail.
constexpr double kTravelM = 12.0 * kMetresPerInch;
// The trail keeps a point every 2 in, enough for the walk's back-up distance and some.
constexpr double kTrailSpacingM = 2.0 * kMetresPerInch;
constexpr std::size_t kTrailPoints = 40;
// A carrot this far off the heading is about as near one way round as the other.
constexpr double kEitherWayRad = 5.0 * kPi / 6.0;

}  // namespace

MotorControlTask::MotorControlTask(const AgentConfig& config, double period_s)
    : geometry_{config.footprint.base_m, config.max_wheel_speed_mps},
      footprint_(config.footprint),
      period_s_(period_s),
      lookahead_m_(config.control.lookahead_m),
      max_turn_step_rps_(config.control.turn_accel_rps2 * period_s),
      turn_radius_m_(config.control.turn_radius_m),
      tight_turn_radius_m_(config.control.tight_turn_radius_m),
      stuck_(config.control.stuck_window_s, config.control.stuck_distance_m),
      trail_(kTrailSpacingM, kTrailPoints),
      turn_round_(kTurnedRoundRad, kTravelM),
      walk_(geometry_, config.seed ^ kSeedSalt),
      blocked_reflex_(config.control.blocked_reflex) {}

Twist MotorControlTask::SteerForward(const AgentState& state, const Vec2& carrot) const {
  const Twist t = SteerToCarrot(state.pose, carrot, geometry_);
  const bool in_place = t.v_mps == 0.0 && t.omega_rps != 0.0;
  if (!in_place) return t;
  const int side = t.omega_rps > 0.0 ? 1 : -1;
  const double off = std::abs(BearingOff(state.pose, carrot));
  for (const double r : {turn_radius_m_, tight_turn_radius_m_}) {
    if (r <= 0.0) continue;
    if (ArcTurnClear(state.belief, state.pose, footprint_, side, r)) {
      return ArcTurnTwist(side, r, geometry_);
    }
    if (off > kEitherWayRad && ArcTurnClear(state.belief, state.pose, footprint_, -side, r)) {
      return ArcTurnTwist(-side, r, geometry_);
    }
  }
  return t;
}

void MotorControlTask::Run(AgentState& state) {
  trail_.Record(state.pose.position());
  const BehaviourDecision& b = state.behaviour;
  WheelSpeeds desired;
  std::optional<WheelSpeeds> intent;  // path following before the slew limit
  std::optional<Vec2> steer_to;       // path following: the point steered to
  bool following = false;
  bool reversing = false;  // the path's first segment, driven backwards
  if (b.open_loop) {
    desired = ClampKeepTurn(*b.open_loop);
  } else if (b.random_walk) {
    desired = TwistToWheels(walk_.Step(state.pose, state.now_s, trail_), geometry_);
  } else if (b.hold) {
    // A declared hold (the evader waiting at its hiding point) stands still: following the path
    // on to a goal it already stands at spun it on the spot until the stuck detector fired.
    desired = WheelSpeeds{};
  } else if ((state.path && !state.path->knots.empty()) || b.goal) {
    const bool on_path = state.path && !state.path->knots.empty();
    reversing = on_path && state.path->reverse_first && state.path->knots.size() >= 2;
    steer_to = reversing ? state.path->knots[1]
               : on_path ? CarrotPoint(state.pose.position(), state.path->knots, lookahead_m_)
                         : *b.goal;
    Twist t = reversing ? ReversePursuit(state.pose, *steer_to, geometry_)
                        : SteerForward(state, *steer_to);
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
    // Following a path whose first segment the map clears, Algorithm 2 reacts only to what the
    // map does not explain. A path blocked further on counts too: reacting to the mapped wall
    // beside the first segment turned the robot off it, against pure pursuit, tick after tick.
    const bool on_clear_path = following && state.path && state.path->FirstSegmentClear();
    const AvoidanceResult r = AvoidObstacles(
        on_clear_path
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
  // Turning round (the way ahead points back along the way the robot came) is a new attempt: the
  // robot found a dead end ahead, or a new goal lies behind it.
  if (steer_to) {
    if (turn_round_.Update(state.pose.position(), *steer_to, trail_)) {
      stuck_.Restart(state.pose.position());
    }
  } else {
    turn_round_.Reset();
  }
  const WheelSpeeds& want = intent ? *intent : desired;
  const bool trying = !b.random_walk && std::abs(want.left) + std::abs(want.right) > 0.05;
  state.stuck = stuck_.Update(state.now_s, state.pose.position(), trying);
}

}  // namespace pe::agent
