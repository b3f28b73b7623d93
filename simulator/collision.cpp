#include "simulator/collision.hpp"

namespace pe::sim {

MoveVerdict JudgeMove(const OccupancyGrid& grid, const Triangle& new_footprint, int self,
                      const std::vector<Triangle>& footprints, const std::vector<Role>& roles) {
  if (TriangleHitsOccupied(grid, new_footprint)) return MoveVerdict::kHitsObstacle;
  MoveVerdict verdict = MoveVerdict::kFree;
  for (std::size_t j = 0; j < footprints.size(); ++j) {
    if (static_cast<int>(j) == self) continue;
    if (!TrianglesIntersect(new_footprint, footprints[j])) continue;
    if (roles[j] == roles[static_cast<std::size_t>(self)]) return MoveVerdict::kHitsRobot;
    verdict = MoveVerdict::kCaptures;
  }
  return verdict;
}

}  // namespace pe::sim
