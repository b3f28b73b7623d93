#pragma once
// Telemetry: at its own rate, fills the telemetry record from the blackboard, the mode timer, the
// frame counters and the scheduler's task status, and flags it for the driver to publish.

#include <string>

#include "agent/config.hpp"
#include "agent/mode_timer.hpp"
#include "agent/scheduler.hpp"
#include "agent/task.hpp"
#include "agent/telemetry.hpp"

namespace pe::agent {

// Where the telemetry task reads and writes; all owned by the firmware and outliving the task.
struct TelemetrySources {
  const ModeTimer* modes = nullptr;
  const FrameCounters* counters = nullptr;
  const Scheduler* scheduler = nullptr;
  TelemetryData* out = nullptr;
};

class TelemetryTask : public Task {
 public:
  TelemetryTask(const AgentConfig& config, TelemetrySources sources);
  std::string Name() const override { return "telemetry"; }
  void Run(AgentState& state) override;

 private:
  std::string robot_id_;
  std::string role_;
  TelemetrySources src_;
};

// Flags a belief-map snapshot as due (the driver encodes and publishes it).
class BeliefSnapshotTask : public Task {
 public:
  std::string Name() const override { return "belief_snapshot"; }
  void Run(AgentState& state) override { state.belief_due = true; }
};

}  // namespace pe::agent
