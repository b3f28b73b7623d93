#pragma once
// Reference shortest paths on the inflated grid used by pe_bench_paths: a cell is blocked when the
// planner's straight-motion band check says so (ClearanceMap::BandBlocked: some point of the cell
// may be closer than base/2 + margin to an obstacle). Both references move between cell centres.
//  - AStar8: 8-connected A* (diagonal steps only when both side cells are free).
//  - VisibilityGraphShortest: A* over the visibility graph of the convex corner cells of the
//    blocked region plus start and goal, with line of sight by the planner's own 4-connected
//    traversal. Exact among paths that bend at cell centres; the continuous optimum around the
//    same inflated obstacles is shorter by at most about a cell per bend.

#include <optional>
#include <vector>

#include "agent/planner/clearance_map.hpp"
#include "agent/planner/footprint.hpp"

namespace pe::planner {

struct ReferencePath {
  double length_m = 0.0;
  std::vector<Vec2> points;
  int vertices = 0;  // graph size (visibility graph) or cells expanded (A*)
};

std::optional<ReferencePath> AStar8(const ClearanceMap& map, const CellIndex& start,
                                    const CellIndex& goal);

std::optional<ReferencePath> VisibilityGraphShortest(const ClearanceMap& map,
                                                     const FootprintChecker& checker,
                                                     const CellIndex& start, const CellIndex& goal);

}  // namespace pe::planner
