#pragma once
// Real time (docs/DESIGN.md section 4): steps on the wall clock, `speed` simulated seconds per wall
// second, with the latest command of each robot. The motor watchdog is keyed to simulated time: a
// robot whose last command arrived more than `watchdog_s` of simulated time ago (or never) stands
// still.

#include "simulator/link.hpp"

namespace pe::sim {

struct RealtimeSettings {
  double speed = 1.0;
  double watchdog_s = 0.25;
};

void RunRealtime(Simulation& sim, Link& link, const RealtimeSettings& settings);

}  // namespace pe::sim
