#pragma once
// The paper's agent: builds the firmware's plug-ins by role (the pursuer's or the evader's
// behaviour layer, and the evolutionary planner task).

#include "agent/config.hpp"
#include "agent/firmware.hpp"
#include "agent/scheduler.hpp"

namespace pe::agent {

// `clock` feeds only the planner's time budget (planner.budget: time). Throws InputError for an
// evader without a goal.
FirmwareParts MakeFirmwareParts(const AgentConfig& config, MonotonicClockUs clock = SteadyClockUs);

}  // namespace pe::agent
