#include "agent/motion_account.hpp"

#include <cmath>

namespace pe::agent {
namespace {

// The summary keeps this many firings with their circumstances (a trapped robot can fire every
// few seconds of a long real-time run).
constexpr std::size_t kMaxFirings = 1000;

}  // namespace

MotionAccount::MotionAccount(double top_speed_mps, double window_s)
    : stall_(top_speed_mps), window_s_(window_s) {}

StuckFiring MotionAccount::Describe(const AgentState& state) const {
  StuckFiring f;
  f.t_s = state.now_s;
  f.position = state.pose.position();
  f.mode = state.behaviour.mode;
  if (!recent_.empty()) {
    double avoiding = 0, guarded = 0, spinning = 0, infeasible = 0;
    for (const Tick& t : recent_) {
      avoiding += t.avoiding;
      guarded += t.guarded;
      spinning += t.spinning;
      infeasible += t.infeasible;
    }
    const double n = static_cast<double>(recent_.size());
    f.avoidance_share = avoiding / n;
    f.guard_share = guarded / n;
    f.spin_share = spinning / n;
    f.infeasible_share = infeasible / n;
  }
  if (state.behaviour.goal) {
    f.has_goal = true;
    f.goal_distance_m = (*state.behaviour.goal - state.pose.position()).norm();
  }
  return f;
}

void MotionAccount::CountCause(const AgentState& state, bool spinning, double dt_s) {
  const BehaviourDecision& b = state.behaviour;
  if (b.random_walk) {
    causes_.random_walk_s += dt_s;
  } else if (state.blocked_reflex_active) {
    causes_.blocked_reflex_s += dt_s;
  } else if (state.body_guard_active) {
    causes_.body_guard_s += dt_s;
  } else if (state.avoidance_active) {
    causes_.avoidance_s += dt_s;
  } else if (!b.goal && !b.open_loop) {
    causes_.no_goal_s += dt_s;
  } else if (state.path && !state.path->feasible) {
    (state.path->first_blocked_knot == 0 ? causes_.infeasible_at_robot_s
                                         : causes_.infeasible_path_s) += dt_s;
  } else if (spinning) {
    causes_.turning_in_place_s += dt_s;
  } else {
    causes_.other_s += dt_s;
  }
}

void MotionAccount::Update(const AgentState& state) {
  const double now_s = state.now_s;
  const WheelSpeeds& w = state.wheels;
  const bool spinning = std::abs(w.left + w.right) < 0.1 * (std::abs(w.left) + std::abs(w.right));
  recent_.push_back({now_s, state.avoidance_active, state.body_guard_active,
                     spinning && std::abs(w.left) + std::abs(w.right) > 0.05,
                     state.path && !state.path->feasible});
  while (!recent_.empty() && now_s - recent_.front().t_s > window_s_) recent_.pop_front();
  if (state.stuck && !was_stuck_) {
    ++stuck_firings_;
    if (firings_.size() < kMaxFirings) firings_.push_back(Describe(state));
  }
  was_stuck_ = state.stuck;
  const bool holding = state.behaviour.hold;
  if (holding) {
    if (!was_holding_) holds_.emplace_back(now_s, now_s);
    holds_.back().second = now_s;
  }
  was_holding_ = holding;
  stall_.Add(now_s, state.pose.position(), holding);
  if (stall_.stalled_now()) CountCause(state, spinning, now_s - last_t_s_);
  last_t_s_ = now_s;
}

}  // namespace pe::agent
