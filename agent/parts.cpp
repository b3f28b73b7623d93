#include "agent/parts.hpp"

#include "agent/adapters/behaviour_adapters.hpp"
#include "agent/tasks/planner_task.hpp"

namespace pe::agent {

FirmwareParts MakeFirmwareParts(const AgentConfig& config, MonotonicClockUs clock) {
  FirmwareParts parts;
  if (config.role == Role::kPursuer && config.behaviour.pursuer_kind == PursuerKind::kNaive) {
    parts.behaviour = std::make_unique<NaivePursuerAdapter>(config);
  } else if (config.role == Role::kPursuer) {
    parts.behaviour = std::make_unique<PursuerAdapter>(config);
  } else if (config.behaviour.evader_kind == EvaderKind::kDirect) {
    parts.behaviour = std::make_unique<DirectEvaderAdapter>(config);
  } else {
    parts.behaviour = std::make_unique<EvaderAdapter>(config);
  }
  parts.planner = std::make_unique<PlannerTask>(config, std::move(clock));
  return parts;
}

}  // namespace pe::agent
