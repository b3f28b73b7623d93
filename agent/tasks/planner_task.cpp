#include "agent/tasks/planner_task.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <span>

#include "agent/planner/flee_term.hpp"
#include "agent/state.hpp"

namespace pe::agent {
namespace {

// Seed offset so that the planner's stream differs from the other seeded parts.
constexpr std::uint64_t kSeedSalt = 0x706c616e6e6572ULL;
// The flee term is rebuilt (and the population re-scored) when the threat moves this far [m].
constexpr double kThreatMovedM = 0.05;

}  // namespace

planner::PlannerSettings PlannerSettingsFor(const AgentConfig& config) {
  return config.planner.settings;
}

PlannerTask::PlannerTask(const AgentConfig& config, MonotonicClockUs clock)
    : cfg_(config.planner),
      arrive_radius_m_(config.goal ? config.goal->radius_m : 12.0 * kMetresPerInch),
      clock_(std::move(clock)),
      planner_(PlannerSettingsFor(config), config.footprint, config.seed ^ kSeedSalt) {}

void PlannerTask::Run(AgentState& state) {
  const BehaviourDecision& b = state.behaviour;
  // New obstacles first, whatever the behaviour does, so the clearance map never falls behind.
  if (occupied_seen_ < state.occupied_log.size()) {
    planner_.NotifyOccupied(std::span<const CellIndex>(state.occupied_log).subspan(occupied_seen_));
    occupied_seen_ = state.occupied_log.size();
  }
  if (!b.goal) {
    state.path.reset();
    state.target_reached = false;
    state.target_unreachable = false;
    infeasible_since_s_ = -1.0;
    return;
  }
  planner_.SetStart(state.pose);
  if (!goal_ || *goal_ != *b.goal) {
    planner_.SetGoal(*b.goal);
    goal_ = *b.goal;
    infeasible_since_s_ = -1.0;
  }
  if (b.flee != flee_) {
    // docs/DESIGN.md section 10: flee is a reward (negative weight) for turning at the first knots.
    planner_.evaluation().set_flee_weight(b.flee ? cfg_.flee_weight : 0.0);
    flee_ = b.flee;
  }
  // ... that hides from where the pursuer was seen (the term is rebuilt when that moves).
  const std::optional<Vec2> threat = b.flee ? b.threat : std::nullopt;
  if (threat.has_value() != threat_.has_value() ||
      (threat && (*threat - *threat_).norm() > kThreatMovedM)) {
    planner_.evaluation().set_flee_term(
        threat ? std::make_shared<planner::SightBreakingTurnTerm>(
                     planner_.settings().flee_knots, state.belief, *threat, cfg_.flee_horizon_m)
               : nullptr);
    threat_ = threat;
  }
  if (cfg_.budget == PlannerBudget::kTime) {
    const std::int64_t deadline_us =
        clock_() + static_cast<std::int64_t>(cfg_.time_budget_ms * 1000.0);
    planner_.RunUntil(state.belief, [&] { return clock_() >= deadline_us; });
  } else {
    planner_.RunCycles(state.belief, cfg_.cycles_per_tick);
  }
  if (!planner_.HasPath()) return;

  const planner::Path& best = planner_.Best();
  PlannedPath out;
  out.knots.assign(best.knots.begin(), best.knots.begin() + best.size);
  out.feasible = !best.collides;
  out.reverse_first = best.reverse_first;
  if (best.collides) {
    const int seg = best.first_blocked_segment < 0 ? best.size : best.first_blocked_segment;
    const int turn = best.first_blocked_turn < 0 ? best.size : best.first_blocked_turn;
    out.first_blocked_knot = std::min(seg, turn);
  }
  out.cost = best.cost;
  out.cycles = static_cast<std::int64_t>(planner_.stats().cycles);
  state.planner_cycles = out.cycles;
  state.path = std::move(out);

  if (best.collides) {
    if (infeasible_since_s_ < 0.0) infeasible_since_s_ = state.now_s;
  } else {
    infeasible_since_s_ = -1.0;
  }
  // A goal walled off on the belief map (no cell route) is unreachable at once.
  state.target_unreachable =
      (best.collides && planner_.NoRoute()) ||
      (infeasible_since_s_ >= 0.0 && state.now_s - infeasible_since_s_ >= cfg_.unreachable_after_s);
  state.target_reached = (state.pose.position() - *b.goal).norm() <= arrive_radius_m_;
}

}  // namespace pe::agent
