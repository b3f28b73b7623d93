#pragma once
// Real time (docs/DESIGN.md section 4): steps on the wall clock, `speed` simulated seconds per wall
// second, with the latest command of each robot. The motor watchdog is keyed to the age of the tick
// a command answers: a robot whose latest command answers a frame more than `watchdog_s` of
// simulated time old (or that has none) stands still, however recently the command arrived.

#include "simulator/link.hpp"

namespace pe::sim {

struct RealtimeSettings {
  double speed = 1.0;
  double watchdog_s = 0.25;
};

void RunRealtime(Simulation& sim, Link& link, const RealtimeSettings& settings);

}  // namespace pe::sim
