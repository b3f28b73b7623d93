#pragma once
// Seeded random obstacle fields for the planner's benchmarks and tests (not for episodes: those
// load pictures): axis-aligned rectangles on a free grid, with discs kept clear around chosen
// points (starts and goals).

#include <cstdint>
#include <vector>

#include "common/grid.hpp"

namespace pe::planner {

struct ObstacleFieldSpec {
  int width = 600;  // cells
  int height = 600;
  double resolution_m = 0.0254;
  int rectangles = 30;
  int min_side_cells = 15;
  int max_side_cells = 90;
  std::vector<Vec2> keep_clear;  // world points with a clear disc around them
  double keep_clear_radius_m = 1.0;
};

// Cells are kFree or kOccupied; the same seed gives the same field.
OccupancyGrid MakeObstacleField(const ObstacleFieldSpec& spec, std::uint64_t seed);

}  // namespace pe::planner
