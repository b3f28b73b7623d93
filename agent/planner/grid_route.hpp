#pragma once
// A route over the clearance map's cells, for the evolutionary planner to start from when its
// population holds no feasible path (docs/DESIGN.md section 11.8). The evolutionary operators
// find a way round one obstacle well but rarely a long detour (back out of a pocket and round a
// row of boxes), so a robot whose every candidate ran through a wall drove into it until the stuck
// detector fired. A* over the cells where the robot's centre may pass (not band blocked), 8-
// connected, with a cost that prefers room to turn (clearance below the apex radius costs more),
// then pulled taut into knots where the robot can turn.

#include <cstdint>
#include <optional>
#include <vector>

#include "agent/planner/clearance_map.hpp"
#include "agent/planner/footprint.hpp"
#include "agent/planner/start_footprint.hpp"
#include "common/geometry.hpp"

namespace pe::planner {

class GridRoute {
 public:
  GridRoute(const FootprintChecker& checker, const StartFootprint& start, const ClearanceMap& map,
            double half_base_m)
      : checker_(&checker), start_(&start), map_(&map), half_base_m_(half_base_m) {}

  // Knots from start (knot 0) to goal (last), at most max_knots of them, or nullopt when no cell
  // route joins them. Near the start (within free_radius_m) cells inside the margin band are
  // passable if the bare robot fits (clearance > half the base): the robot may stand there.
  std::optional<std::vector<Vec2>> Find(const Pose2& start, const Vec2& goal, int max_knots,
                                        double free_radius_m);

  // Cells expanded by every search so far (the search's cost).
  std::uint64_t cells_expanded() const { return expanded_; }

 private:
  bool Passable(int ix, int iy) const;
  std::vector<Vec2> PullTaut(const std::vector<int>& cells, const Pose2& start, const Vec2& goal,
                             int max_knots) const;

  const FootprintChecker* checker_;
  const StartFootprint* start_;
  const ClearanceMap* map_;
  double half_base_m_;
  CellIndex free_lo_, free_hi_;  // the box round the start where the band is relaxed
  Vec2 free_centre_ = Vec2::Zero();
  double free_radius_m_ = 0.0;
  std::vector<float> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> stamp_;  // g_ and parent_ hold for the search of this stamp
  std::uint32_t search_ = 0;
  std::uint64_t expanded_ = 0;
};

}  // namespace pe::planner
