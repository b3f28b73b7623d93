#include "agent/tasks/motor_control_task.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "agent/reactive/obstacle_avoidance.hpp"
#include "agent/reactive/pure_pursuit.hpp"
#include "agent/state.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {
namespace {

// The random walk holds a heading for 1-3 s of sensor time, then draws a new one.
constexpr double kWalkMinHoldS = 1.0;
constexpr double kWalkMaxHoldS = 3.0;
// ... after backing off along the robot's own trail for this far (or this long at most), at this
// share of full speed. The trail is where the robot came from, so it is free: a robot wedged in a
// dead end too narrow to turn in gets out the way it came in.
constexpr double kWalkBackUpM = 24.0 * kMetresPerInch;
constexpr double kWalkBackUpMaxS = 2.5;
constexpr double kWalkBackUpSpeed = 0.5;
constexpr double kWalkBackUpReachedM = 1.0 * kMetresPerInch;
// Without a trail (just started), back off straight for this long.
constexpr double kWalkBackUpBlindS = 0.75;
// The trail keeps a point every 2 in, enough for the back-up distance and some.
constexpr double kTrailSpacingM = 2.0 * kMetresPerInch;
constexpr std::size_t kTrailPoints = 40;
// Seed offset so that the motor task's stream differs from other seeded parts.
constexpr std::uint64_t kSeedSalt = 0x6d6f746f72ULL;

}  // namespace

MotorControlTask::MotorControlTask(const AgentConfig& config, double period_s)
    : geometry_{config.footprint.base_m, config.max_wheel_speed_mps},
      footprint_(config.footprint),
      period_s_(period_s),
      lookahead_m_(config.control.lookahead_m),
      max_turn_step_rps_(config.control.turn_accel_rps2 * period_s),
      stuck_(config.control.stuck_window_s, config.control.stuck_distance_m),
      rng_(config.seed ^ kSeedSalt) {}

void MotorControlTask::RecordTrail(const Vec2& position) {
  if (!trail_.empty() && (position - trail_.back()).norm() < kTrailSpacingM) return;
  trail_.push_back(position);
  if (trail_.size() > kTrailPoints) trail_.pop_front();
}

std::optional<Vec2> MotorControlTask::TrailPointBack(const Vec2& position,
                                                     double distance_m) const {
  double walked = 0.0;
  Vec2 from = position;
  for (auto it = trail_.rbegin(); it != trail_.rend(); ++it) {
    walked += (*it - from).norm();
    from = *it;
    if (walked >= distance_m) return *it;
  }
  return std::nullopt;
}

Twist MotorControlTask::RandomWalk(const AgentState& state) {
  const double v_back = kWalkBackUpSpeed * geometry_.max_wheel_speed_mps;
  if (walk_change_s_ < 0.0) {
    // A fresh walk starts by backing off: a robot wedged apex-first against a wall end can
    // neither turn in place nor go forward without touching it.
    back_up_to_ = TrailPointBack(state.pose.position(), kWalkBackUpM);
    walk_change_s_ = state.now_s + (back_up_to_ ? kWalkBackUpMaxS : kWalkBackUpBlindS);
    walk_heading_rad_ = state.pose.theta;
    backing_up_ = true;
  }
  if (backing_up_ && state.now_s < walk_change_s_) {
    if (!back_up_to_) return {-v_back, 0.0};
    // Reverse pure pursuit: the arc through the robot, tangent to its heading, that ends at the
    // trail point; driven backwards its curvature is 2 y / d^2 in the robot's frame.
    const Vec2 to = *back_up_to_ - state.pose.position();
    const double d2 = to.squaredNorm();
    if (d2 > kWalkBackUpReachedM * kWalkBackUpReachedM) {
      const double c = std::cos(state.pose.theta), s = std::sin(state.pose.theta);
      const double x = c * to.x() + s * to.y();
      const double y = -s * to.x() + c * to.y();
      const double w_max = 2.0 * geometry_.max_wheel_speed_mps / geometry_.wheel_base_m;
      const double omega = x < 0.0 ? std::clamp(-v_back * 2.0 * y / d2, -w_max, w_max) : 0.0;
      return {-v_back, omega};
    }
  }
  backing_up_ = false;
  if (state.now_s >= walk_change_s_) {
    std::uniform_real_distribution<double> turn(-kPi, kPi);
    std::uniform_real_distribution<double> hold(kWalkMinHoldS, kWalkMaxHoldS);
    walk_heading_rad_ = WrapAngle(state.pose.theta + turn(rng_));
    walk_change_s_ = state.now_s + hold(rng_);
  }
  return SteerToHeading(state.pose, walk_heading_rad_, geometry_);
}

WheelSpeeds MotorControlTask::GuardBody(const AgentState& state, const WheelSpeeds& wheels) const {
  if (state.belief.cells().empty()) return wheels;
  const auto hits = [&](const Twist& t) {
    // One period ahead, straight-line approximation of the arc (a few cm at most).
    const Pose2 next{state.pose.x + t.v_mps * std::cos(state.pose.theta) * period_s_,
                     state.pose.y + t.v_mps * std::sin(state.pose.theta) * period_s_,
                     state.pose.theta + t.omega_rps * period_s_};
    return TriangleHitsOccupied(state.belief, TriangleVertices(next, footprint_));
  };
  const Twist t = WheelsToTwist(wheels, geometry_);
  if (!hits(t) || TriangleHitsOccupied(state.belief, TriangleVertices(state.pose, footprint_))) {
    return wheels;
  }
  // The sweep would put a corner of the body (which the front range sensors do not watch) into a
  // known obstacle, and the whole move would be refused: keep the part that is free.
  if (const Twist straight{t.v_mps, 0.0}; !hits(straight))
    return TwistToWheels(straight, geometry_);
  if (const Twist spin{0.0, t.omega_rps}; !hits(spin)) return TwistToWheels(spin, geometry_);
  return wheels;
}

void MotorControlTask::Run(AgentState& state) {
  RecordTrail(state.pose.position());
  const BehaviourDecision& b = state.behaviour;
  WheelSpeeds desired;
  std::optional<WheelSpeeds> intent;  // path following before the slew limit
  bool following = false;
  if (b.open_loop) {
    desired = ClampKeepTurn(*b.open_loop);
  } else if (b.random_walk) {
    desired = TwistToWheels(RandomWalk(state), geometry_);
  } else if ((state.path && !state.path->knots.empty()) || b.goal) {
    Twist t = state.path && !state.path->knots.empty()
                  ? PurePursuit(state.pose, state.path->knots, lookahead_m_, geometry_)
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
  if (!b.random_walk) walk_change_s_ = -1.0;  // a new walk starts with a fresh heading

  WheelSpeeds out = desired;
  state.avoidance_active = false;
  // Backing off is a reverse move: the front range sensors say nothing about it.
  if (b.avoid_obstacles && !(b.random_walk && backing_up_)) {
    const AvoidanceResult r = AvoidObstacles(state.frame.ranges, desired, geometry_, period_s_);
    out = r.wheels;
    state.avoidance_active = r.overridden;
  }
  const WheelSpeeds guarded = b.open_loop ? out : GuardBody(state, out);
  state.body_guard_active = !(guarded == out);
  out = guarded;
  state.wheels = out;

  const double turn = WheelsToTwist(out, geometry_).omega_rps;
  // The path's own smoothness: reactive overrides (Algorithm 2, the body guard) are left out.
  const bool path_tick = following && !state.avoidance_active && !state.body_guard_active;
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
  const WheelSpeeds& want = intent ? *intent : desired;
  const bool trying = !b.random_walk && std::abs(want.left) + std::abs(want.right) > 0.05;
  state.stuck = stuck_.Update(state.now_s, state.pose.position(), trying);
}

}  // namespace pe::agent
