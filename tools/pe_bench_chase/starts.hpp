#pragma once
// pe_bench_chase's starts, drawn from the episode seed on the TRUE map (the tool may read it; the
// agents never do): both robots in free space, in each other's line of sight at a set distance,
// facing each other, and the evader's goal on its far side from the pursuer, at least 300 in away
// and reachable for its footprint. The same (map, seed, distance) always gives the same start.

#include <cstdint>
#include <optional>
#include <vector>

#include "agent/planner/clearance_map.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"
#include "common/ray_caster.hpp"

namespace pe::bench_chase {

struct ChaseStart {
  Pose2 pursuer;
  Pose2 evader;
  Vec2 goal = Vec2::Zero();
};

struct StartRules {
  TriangleShape robot;  // both robots' footprint (18 x 12 in)
  // Free space: clearance of circumradius + margin_m round the centroid. 18 in: the range sensors'
  // reach (18 in from the apex) stays clear while the robot turns on the spot, so that Algorithm 2
  // does not fight its first turn (with 3 in, evaders that started next to a wall were stuck for
  // their first 3 s, both kinds, arena seed 2 of the smoke run).
  double margin_m = 18.0 * kMetresPerInch;
  double min_goal_m = 300.0 * kMetresPerInch;  // goal at least this far from the evader
  double goal_cone_rad = kPi / 3;              // goal within this of straight away from the pursuer
  int max_tries = 20000;                       // draws before giving up on a seed
};

class StartSampler {
 public:
  // Keeps a reference: `truth` must outlive the sampler.
  StartSampler(const OccupancyGrid& truth, const StartRules& rules = {});

  // nullopt when max_tries draws found no start (a map too tight for the distance).
  std::optional<ChaseStart> Sample(std::uint64_t seed, double distance_m) const;

  // The footprint test: the robot's triangle clear of obstacles and, so that it can turn on the
  // spot, clearance of its circumradius + margin round the centroid (the planner's clearance map).
  bool Free(const Pose2& pose) const;
  // An unobstructed straight line between the two points on the true map.
  bool InSight(const Vec2& a, const Vec2& b) const;
  // Cells (grid.Index) the evader's centroid reaches from `from` (mapgen's GoalReachable test).
  std::vector<std::uint8_t> Reachable(const Vec2& from) const;
  // Far side: the angle at the evader between "away from the pursuer" and the goal is at most
  // goal_cone_rad; far: at least min_goal_m; and reachable.
  bool GoalOk(const ChaseStart& s, const std::vector<std::uint8_t>& reachable) const;

  const StartRules& rules() const { return rules_; }

 private:
  const OccupancyGrid* truth_;
  StartRules rules_;
  planner::ClearanceMap clearance_;
  StaticRayCaster caster_;
};

}  // namespace pe::bench_chase
