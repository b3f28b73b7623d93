#include "agent/planner/obstacle_field.hpp"

#include <random>

namespace pe::planner {

OccupancyGrid MakeObstacleField(const ObstacleFieldSpec& spec, std::uint64_t seed) {
  OccupancyGrid grid(spec.width, spec.height, spec.resolution_m, Vec2::Zero(), Cell::kFree);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> side(spec.min_side_cells, spec.max_side_cells);
  std::uniform_int_distribution<int> px(0, spec.width - 1);
  std::uniform_int_distribution<int> py(0, spec.height - 1);
  for (int r = 0; r < spec.rectangles; ++r) {
    const int w = side(rng), h = side(rng);
    const int x0 = px(rng) - w / 2, y0 = py(rng) - h / 2;
    for (int iy = std::max(y0, 0); iy < std::min(y0 + h, spec.height); ++iy) {
      for (int ix = std::max(x0, 0); ix < std::min(x0 + w, spec.width); ++ix) {
        grid.Set(ix, iy, Cell::kOccupied);
      }
    }
  }
  for (const Vec2& p : spec.keep_clear) {
    for (int iy = 0; iy < spec.height; ++iy) {
      for (int ix = 0; ix < spec.width; ++ix) {
        if ((grid.CellCenter(ix, iy) - p).norm() <= spec.keep_clear_radius_m) {
          grid.Set(ix, iy, Cell::kFree);
        }
      }
    }
  }
  return grid;
}

}  // namespace pe::planner
