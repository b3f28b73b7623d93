#pragma once
// Lockstep (docs/DESIGN.md section 4): for every tick, one frame per robot, then wait until every
// robot has answered with a command for that tick and this episode's nonce; resend unanswered
// frames after `resend_s` of wall time; abort naming the silent robot after `silence_timeout_s`
// (`startup_timeout_s` for tick 0, the start-up handshake). Waits block in the bus (no sleep).

#include "simulator/link.hpp"

namespace pe::sim {

struct LockstepSettings {
  double resend_s = 0.020;
  double silence_timeout_s = 5.0;
  double startup_timeout_s = 30.0;
};

// Wall time of a lockstep run: its start-up (until every robot answered tick 0: processes that
// come up, subscribe and load their maps) and the ticks after it, which the real-time factor of a
// benchmark divides by.
struct LockstepTiming {
  double startup_wall_s = 0.0;
  double ticks_wall_s = 0.0;
};

// Runs until the episode is over (or a stop is requested: aborted, "interrupted").
LockstepTiming RunLockstep(Simulation& sim, Link& link, const LockstepSettings& settings);

}  // namespace pe::sim
