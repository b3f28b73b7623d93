#include "agent/planner/clearance_map.hpp"

#include <gtest/gtest.h>

#include <random>

#include "agent/planner/obstacle_field.hpp"
#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

using test::kRes;

void ExpectSame(const ClearanceMap& a, const ClearanceMap& b) {
  ASSERT_EQ(a.width(), b.width());
  for (int iy = 0; iy < a.height(); ++iy) {
    for (int ix = 0; ix < a.width(); ++ix) {
      ASSERT_FLOAT_EQ(a.CentreClearance(ix, iy), b.CentreClearance(ix, iy)) << ix << "," << iy;
      ASSERT_EQ(a.BandBlocked(ix, iy), b.BandBlocked(ix, iy)) << ix << "," << iy;
    }
  }
}

TEST(ClearanceMap, DistancesToAWallAndTheBorder) {
  OccupancyGrid g = test::FreeMap(100);
  g.Set(50, 50, Cell::kOccupied);
  ClearanceMap map(0.3, 0.15);
  map.Rebuild(g);
  EXPECT_FLOAT_EQ(map.CentreClearance(50, 50), 0.0f);
  // Centre of (55, 50) to the square of (50, 50): 4.5 cells.
  EXPECT_NEAR(map.CentreClearance(55, 50), 4.5 * kRes, 1e-6);
  EXPECT_NEAR(map.CentreClearance(53, 54), std::hypot(2.5, 3.5) * kRes, 1e-6);
  // The map border is a wall: cell 2 is 2.5 cells from it.
  EXPECT_NEAR(map.CentreClearance(2, 20), 2.5 * kRes, 1e-6);
  EXPECT_TRUE(map.BandBlocked(-1, 20));
  // Far cells are capped, not exact.
  EXPECT_GE(map.CentreClearance(20, 20), 0.3);
}

TEST(ClearanceMap, IncrementalOccupiedMatchesRebuild) {
  ObstacleFieldSpec spec;
  spec.width = spec.height = 150;
  spec.rectangles = 6;
  OccupancyGrid g = MakeObstacleField(spec, 3);
  ClearanceMap incremental(0.33, 0.16);
  incremental.Rebuild(g);
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<int> cell(0, 149);
  std::vector<CellIndex> fresh;
  for (int i = 0; i < 200; ++i) {
    const CellIndex c{cell(rng), cell(rng)};
    g.Set(c, Cell::kOccupied);
    fresh.push_back(c);
  }
  const std::uint64_t v = incremental.version();
  incremental.MarkOccupied(fresh);
  EXPECT_GT(incremental.version(), v);
  ClearanceMap full(0.33, 0.16);
  full.Rebuild(g);
  ExpectSame(incremental, full);
}

TEST(ClearanceMap, IncrementalFreedMatchesRebuild) {
  ObstacleFieldSpec spec;
  spec.width = spec.height = 150;
  spec.rectangles = 8;
  OccupancyGrid g = MakeObstacleField(spec, 5);
  ClearanceMap incremental(0.33, 0.16);
  incremental.Rebuild(g);
  std::vector<CellIndex> freed;
  for (int iy = 0; iy < 150; iy += 3) {
    for (int ix = 0; ix < 150; ix += 5) {
      if (g.At(ix, iy) == Cell::kOccupied) {
        g.Set(ix, iy, Cell::kFree);
        freed.push_back({ix, iy});
      }
    }
  }
  ASSERT_FALSE(freed.empty());
  incremental.MarkFreed(g, freed);
  ClearanceMap full(0.33, 0.16);
  full.Rebuild(g);
  ExpectSame(incremental, full);
}

TEST(ClearanceMap, UnknownCountsAsFree) {
  OccupancyGrid g(60, 60, kRes, Vec2::Zero(), Cell::kUnknown);
  ClearanceMap map(0.3, 0.15);
  map.Rebuild(g);
  EXPECT_FALSE(map.BandBlocked(30, 30));
}

}  // namespace
}  // namespace pe::planner
