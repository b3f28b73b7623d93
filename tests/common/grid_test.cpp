#include "common/grid.hpp"

#include <gtest/gtest.h>

namespace pe {
namespace {

OccupancyGrid DiagonalWall() {
  OccupancyGrid g(40, 40, 0.1, Vec2(0, 0), Cell::kFree);
  for (int i = 0; i < 40; ++i) g.Set(i, i, Cell::kOccupied);  // one-pixel diagonal, 8-connected
  return g;
}

TEST(Grid, WorldCellRoundTripFollowsRosConvention) {
  const OccupancyGrid g(10, 20, 0.5, Vec2(-1.0, 2.0));
  EXPECT_EQ(g.WorldToCell({-1.0, 2.0}), (CellIndex{0, 0}));
  EXPECT_EQ(g.WorldToCell({-0.4, 3.1}), (CellIndex{1, 2}));
  EXPECT_NEAR(g.CellCenter(1, 2).x(), -0.25, 1e-12);
  EXPECT_NEAR(g.CellCenter(1, 2).y(), 3.25, 1e-12);
  EXPECT_TRUE(g.IsOccupied(-1, 0));  // the border is a wall
}

TEST(Grid, RayStopsAtFirstOccupiedCell) {
  OccupancyGrid g(20, 20, 0.1, Vec2(0, 0), Cell::kFree);
  g.Set(10, 5, Cell::kOccupied);
  EXPECT_NEAR(CastRay(g, {0.05, 0.55}, {1, 0}, 5.0), 0.95, 1e-9);
  EXPECT_NEAR(CastRay(g, {0.05, 0.55}, {0, 1}, 1.0), 1.0, 1e-9);    // max range
  EXPECT_NEAR(CastRay(g, {0.05, 0.55}, {-1, 0}, 5.0), 0.05, 1e-9);  // the border
}

TEST(Grid, OnePixelDiagonalWallBlocksEveryRay) {
  const OccupancyGrid g = DiagonalWall();
  // From below the diagonal, every direction towards it must stop on it.
  const Vec2 origin(3.0, 0.7);
  for (int k = 0; k < 3600; ++k) {
    const double a = 2 * kPi * k / 3600.0;
    const Vec2 dir(std::cos(a), std::sin(a));
    const double d = CastRay(g, origin, dir, 10.0);
    const Vec2 end = origin + dir * (d + 1e-6);
    const CellIndex c = g.WorldToCell(end);
    // The ray either hit the diagonal (or the border), never a cell above it.
    EXPECT_FALSE(g.InBounds(c) && c.y > c.x) << "ray " << a << " leaked to " << c.x << "," << c.y;
  }
}

TEST(Grid, OnePixelDiagonalWallBlocksTriangles) {
  const OccupancyGrid g = DiagonalWall();
  const TriangleShape tiny{0.03, 0.02};  // smaller than a cell
  // A tiny triangle placed exactly on a touching corner still overlaps the wall.
  EXPECT_TRUE(TriangleHitsOccupied(g, TriangleVertices({1.0, 1.0, 0.3}, tiny)));
  EXPECT_FALSE(TriangleHitsOccupied(g, TriangleVertices({1.5, 0.5, 0.3}, tiny)));
}

}  // namespace
}  // namespace pe
