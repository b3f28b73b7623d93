#pragma once
// Collision rules of one physics substep: a move whose new footprint overlaps an obstacle is
// refused; robots do not pass through each other, except that a pursuer touching an evader is a
// capture (the move is allowed and the episode ends).

#include <vector>

#include "common/grid.hpp"
#include "common/scenario.hpp"

namespace pe::sim {

enum class MoveVerdict { kFree, kHitsObstacle, kHitsRobot, kCaptures };

// `others` are the current footprints and roles of every robot, `self` is skipped.
MoveVerdict JudgeMove(const OccupancyGrid& grid, const Triangle& new_footprint, int self,
                      const std::vector<Triangle>& footprints, const std::vector<Role>& roles);

}  // namespace pe::sim
