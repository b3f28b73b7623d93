#include "common/grid.hpp"

#include <algorithm>
#include <cassert>

namespace pe {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution_m, Vec2 origin, Cell fill)
    : width_(width), height_(height), resolution_m_(resolution_m), origin_(std::move(origin)) {
  assert(width > 0 && height > 0 && resolution_m > 0.0);
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

bool OccupancyGrid::ContainsWorld(const Vec2& p) const { return InBounds(WorldToCell(p)); }

double CastRay(const OccupancyGrid& grid, const Vec2& origin, const Vec2& dir, double max_range_m) {
  return TraverseRay(grid, origin, dir, max_range_m,
                     [&](int ix, int iy, double) { return grid.IsOccupied(ix, iy); });
}

bool TriangleHitsOccupied(const OccupancyGrid& grid, const Triangle& tri) {
  Vec2 lo = tri[0];
  Vec2 hi = tri[0];
  for (const Vec2& v : tri) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const CellIndex c0 = grid.WorldToCell(lo);
  const CellIndex c1 = grid.WorldToCell(hi);
  const double res = grid.resolution_m();
  for (int iy = c0.y; iy <= c1.y; ++iy) {
    for (int ix = c0.x; ix <= c1.x; ++ix) {
      if (!grid.IsOccupied(ix, iy)) continue;
      const Vec2 cell_lo(grid.origin().x() + ix * res, grid.origin().y() + iy * res);
      if (TriangleIntersectsBox(tri, cell_lo, cell_lo + Vec2(res, res))) return true;
    }
  }
  return false;
}

}  // namespace pe
