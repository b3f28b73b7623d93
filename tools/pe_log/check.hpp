#pragma once
// Determinism audit: re-runs a logged lockstep episode through the simulator's own code
// (pe::sim::Simulation driven by pe::sim::RunLockstep) with the logged motor commands on a
// replay bus, and compares every re-simulated TRUTH with the logged one, bit for bit.
//
// The command applied at tick k is the first MOTOR_<ID> message of the episode answering tick k
// (resends of a frame are answered with the same cached command, so later ones are duplicates).

#include <cstdint>
#include <string>

#include "common/scenario.hpp"
#include "tools/pe_log/episode_log.hpp"

namespace pe::logs {

struct CheckResult {
  bool match = false;
  std::int64_t ticks_simulated = 0;      // ticks re-simulated
  std::int64_t ticks_compared = 0;       // of those, with a logged TRUTH to compare
  std::int64_t ticks_without_truth = 0;  // logged TRUTH missing (the logger lost it)
  std::int64_t first_bad_tick = -1;      // -1 when it matched
  std::string difference;                // what differs at first_bad_tick (or at the end)
  std::string note;                      // e.g. an aborted episode whose commands stop early
};

// `log` must come from a lockstep episode of `scenario` on `grid`.
CheckResult CheckEpisode(const EpisodeLog& log, const Scenario& scenario,
                         const OccupancyGrid& grid);

}  // namespace pe::logs
