#pragma once
// A frontier-exploration baseline (Yamauchi 1997, "A frontier-based approach for autonomous
// exploration"): go to the nearest frontier, where known free space meets unknown space. For
// comparing coverage with the paper's maximum-visibility explore (pe_bench_explore); it does not
// look for the evader.
//
// Frontier cells: known-free cells with an unknown 4-neighbour. Frontier regions: 8-connected
// groups of frontier cells; regions smaller than min_region_cells are ignored (mapping noise).
// The target is the first region cell that the robot can stand on (a seed candidate: reachable
// and with the seed clearance), in order of 4-connected path length from the robot over the
// reachable cells: Yamauchi's "nearest accessible frontier". Re-chosen when reached, when it stops
// being a frontier cell, when the planner reports it unreachable, or when the robot is stuck
// (after a bounded random walk); at most rechoose_hz.

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "agent/behaviour/modes.hpp"
#include "agent/behaviour/visibility.hpp"

namespace pe::behaviour {

struct FrontierSettings {
  SeedSettings seeds;        // clearances (seed_clearance_m, passage_clearance_m)
  int min_region_cells = 8;  // [1, 10000] smaller frontier regions are ignored
  double rechoose_hz = 2.0;  // (0, 20]
  double arrive_radius_m = 12 * kMetresPerInch;  // (0, 2]
  double random_walk_s = 3.0;                    // (0, 30] after the firmware reports stuck
};

// Per cell (row-major): 1 for a known-free cell with an unknown 4-neighbour.
std::vector<std::uint8_t> FrontierCells(const OccupancyGrid& belief);

// Labels the 8-connected regions of `frontier` (0 = none, else region id from 1) and returns the
// size of each region, indexed by id (entry 0 unused).
std::vector<int> LabelFrontierRegions(const OccupancyGrid& belief,
                                      std::span<const std::uint8_t> frontier,
                                      std::vector<int>& labels);

// The nearest accessible frontier cell's centre (see above) for a robot at `start`, searched over
// known-free reachable cells; nullopt when no region of min_region_cells has a candidate cell.
std::optional<Vec2> NearestFrontier(const OccupancyGrid& belief, const SeedCandidates& candidates,
                                    const ReachableSet& reach, const Vec2& start,
                                    int min_region_cells);

class FrontierBehaviour {
 public:
  explicit FrontierBehaviour(const FrontierSettings& settings = {});

  BehaviourOutput Step(const BehaviourInput& in);

  static constexpr std::array<std::string_view, 2> kModeNames = {"frontier", "random_walk"};
  std::span<const std::string_view> ModeNames() const { return kModeNames; }
  const std::vector<double>& ModeSeconds() const { return clock_.seconds(); }
  // How many targets were chosen.
  int choices() const { return choices_; }

 private:
  void UpdateTarget(const BehaviourInput& in);

  FrontierSettings settings_;
  ModeClock clock_;
  RateLimit rechoose_;
  FieldCache fields_;
  CandidateCache candidates_;
  std::optional<Vec2> goal_;
  bool walking_ = false;
  double walk_until_s_ = 0.0;
  int choices_ = 0;
};

}  // namespace pe::behaviour
