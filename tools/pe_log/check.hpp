#pragma once
// Determinism audit: re-runs a logged lockstep episode through the simulator's own code
// (pe::sim::Simulation driven by pe::sim::RunLockstep) with the logged motor commands on a
// replay bus, and compares every re-simulated TRUTH with the logged one, bit for bit.
//
// The command applied at tick k is the first MOTOR_<ID> message of the episode answering tick k
// (resends of a frame are answered with the same cached command, so later ones are duplicates).
// lcm-logger can lose a message on UDP: a command missing from the log is then rebuilt from the
// wheel speeds of the logged TRUTH of its tick (the physics uses nothing else of a command, so
// the re-simulation stays bit-exact; that tick's wheel speeds are then not an independent check,
// its pose still is). Such ticks are counted and named.

#include <cstdint>
#include <string>
#include <vector>

#include "common/scenario.hpp"
#include "tools/pe_log/episode_log.hpp"

namespace pe::logs {

struct CheckResult {
  bool match = false;
  std::int64_t ticks_simulated = 0;      // ticks re-simulated
  std::int64_t ticks_compared = 0;       // of those, with a logged TRUTH to compare
  std::int64_t ticks_without_truth = 0;  // logged TRUTH missing (the logger lost it)
  std::int64_t first_bad_tick = -1;      // -1 when it matched
  // The audit stopped at first_bad_tick because the log lost that tick's command and TRUTH (not a
  // difference: lcm-logger's subscription queue of 30 drops messages when it falls behind).
  bool gap = false;
  std::string difference;            // what differs at first_bad_tick (or at the end)
  std::string note;                  // e.g. an aborted episode whose commands stop early
  std::vector<std::string> rebuilt;  // commands rebuilt from TRUTH, as "tick 875: P1"
};

// `log` must come from a lockstep episode of `scenario` on `grid`.
CheckResult CheckEpisode(const EpisodeLog& log, const Scenario& scenario,
                         const OccupancyGrid& grid);

}  // namespace pe::logs
