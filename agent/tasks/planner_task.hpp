#pragma once
// Planner: runs the anytime evolutionary planner (agent/planner/) on the agent's belief and
// publishes its best path on the blackboard for motor control.
//
// Each run: the start follows the odometry pose; the goal is retargeted (not rebuilt) when the
// behaviour's goal moves; the flee flag sets the evaluation's early-turn reward; cells that
// mapping marked occupied since the last run go to the planner incrementally; then either a fixed
// number of cycles (budget: cycles, deterministic, lockstep) or cycles until a wall-time deadline
// (budget: time, real-time runs only). Writes state.path, and the goal's reachability and arrival
// for the behaviour's next run.

#include <cstddef>
#include <optional>

#include "agent/config.hpp"
#include "agent/planner/planner.hpp"
#include "agent/scheduler.hpp"
#include "agent/task.hpp"

namespace pe::agent {

// The planner's own settings from the agent configuration (population from config.planner).
planner::PlannerSettings PlannerSettingsFor(const AgentConfig& config);

class PlannerTask : public Task {
 public:
  // `clock` is read only under budget: time (the deadline of each run).
  PlannerTask(const AgentConfig& config, MonotonicClockUs clock = SteadyClockUs);
  std::string Name() const override { return "planner"; }
  void Run(AgentState& state) override;

  const planner::Planner& planner() const { return planner_; }

 private:
  PlannerConfig cfg_;
  double arrive_radius_m_;
  MonotonicClockUs clock_;
  planner::Planner planner_;
  std::optional<Vec2> goal_;
  bool flee_ = false;
  std::optional<Vec2> threat_;     // the flee term's pursuer position
  std::size_t occupied_seen_ = 0;  // cursor into state.occupied_log
  double infeasible_since_s_ = -1.0;
};

}  // namespace pe::agent
