#pragma once
// Real time (docs/DESIGN.md section 4): steps on the wall clock, `speed` simulated seconds per wall
// second, with the latest command of each robot. The motor watchdog is keyed to the age of the tick
// a command answers: a robot whose latest command answers a frame more than `watchdog_s` of
// simulated time old (or that has none) stands still, however recently the command arrived.

#include <cstdint>
#include <string>
#include <vector>

#include "simulator/link.hpp"

namespace pe::sim {

// A robot whose newest command answers a frame more than `agent_timeout_s` of simulated time old
// (or that has answered none that long into the episode) has a dead agent: EPISODE's reason names
// it while the episode runs, and with `abort_on_silent_agent` the episode ends as aborted.
struct RealtimeSettings {
  double speed = 1.0;
  double watchdog_s = 0.25;
  double agent_timeout_s = 2.0;
  bool abort_on_silent_agent = false;
};

// Simulated time from the tick a robot's newest command answers (latest_tick; -1: none yet) to the
// simulation's present tick [s].
double AnsweredAgeS(const Simulation& sim, std::int64_t latest_tick);

// The robots (ids, in scenario order) whose newest command answers a tick more than timeout_s old
// (latest_tick per robot, -1: none yet), as "robot E1 silent for 2.5 s (newest command answers
// tick 9)", "; "-separated ("" when none).
std::string SilentAgents(const Simulation& sim, const std::vector<std::int64_t>& latest_tick,
                         double timeout_s);

void RunRealtime(Simulation& sim, Link& link, const RealtimeSettings& settings);

}  // namespace pe::sim
