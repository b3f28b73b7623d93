#include "agent/planner/footprint.hpp"

#include <gtest/gtest.h>

#include <random>

#include "agent/planner/obstacle_field.hpp"
#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

using test::kRes;

struct Fixture {
  explicit Fixture(const OccupancyGrid& g, double margin_m = 0.005)
      : grid(g),
        radii(FootprintRadii::For(shape, margin_m)),
        map(radii.outer_m, radii.band_m),
        checker(radii, map) {
    map.Rebuild(grid);
  }
  OccupancyGrid grid;
  TriangleShape shape;
  FootprintRadii radii;
  ClearanceMap map;
  FootprintChecker checker;
};

TEST(Footprint, RadiiOfThePaperRobot) {
  const FootprintRadii r = FootprintRadii::For(TriangleShape{}, 0.0);
  EXPECT_NEAR(r.band_m, 6.0 * kRes, 1e-12);
  EXPECT_NEAR(r.inner_m, std::hypot(6.0, 6.0) * kRes, 1e-12);
  EXPECT_NEAR(r.outer_m, 12.0 * kRes, 1e-12);
  // The front edges leave the rear-corner disc at (8.4, 1.2) in: atan(1.2 / 8.4).
  EXPECT_NEAR(r.beta_rad, std::atan2(1.2, 8.4), 1e-9);
}

// "Free" must really be free for the exact triangle: sample poses along free segments (heading
// along the segment) and through free turns, against TriangleHitsOccupied.
TEST(Footprint, FreeSegmentsAndTurnsAreFreeForTheTriangle) {
  ObstacleFieldSpec spec;
  spec.width = spec.height = 200;
  spec.rectangles = 14;
  spec.min_side_cells = 3;  // thin walls too
  spec.max_side_cells = 40;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(0.0, 200 * kRes);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int free_segments = 0, free_turns = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Fixture f(MakeObstacleField(spec, seed));
    for (int trial = 0; trial < 1500; ++trial) {
      const Vec2 a(coord(rng), coord(rng));
      const Vec2 b = a + Vec2(coord(rng), coord(rng)) * 0.3 - Vec2(1, 1) * 0.15 * 200 * kRes;
      const Vec2 d = b - a;
      const double h = std::atan2(d.y(), d.x());
      // As the planner checks a path: the turn onto the segment at a, the segment, the turn at b.
      if (f.checker.TurnFree(a, angle(rng), h) && f.checker.SegmentFree(a, b) &&
          f.checker.TurnFree(b, h, angle(rng))) {
        // The robot heading along the segment, every ~1/4 inch.
        ++free_segments;
        const int steps = static_cast<int>(d.norm() / (0.25 * kRes)) + 1;
        for (int k = 0; k <= steps; ++k) {
          const Vec2 p = a + d * (static_cast<double>(k) / steps);
          ASSERT_FALSE(TriangleHitsOccupied(f.grid, TriangleVertices({p.x(), p.y(), h}, f.shape)))
              << "segment (" << a.transpose() << ") -> (" << b.transpose() << ") at " << k;
        }
      }
      const double h_in = angle(rng), h_out = angle(rng);
      if (f.checker.TurnFree(a, h_in, h_out)) {
        ++free_turns;
        const double turn = WrapAngle(h_out - h_in);
        for (int k = 0; k <= 90; ++k) {
          const double th = h_in + turn * k / 90.0;
          ASSERT_FALSE(TriangleHitsOccupied(f.grid, TriangleVertices({a.x(), a.y(), th}, f.shape)))
              << "turn at (" << a.transpose() << ") " << h_in << " -> " << h_out;
        }
      }
    }
  }
  EXPECT_GT(free_segments, 200);
  EXPECT_GT(free_turns, 1000);
}

TEST(Footprint, PassesAWallWithAnInchToSpare) {
  // A wall along y; the robot drives parallel to it with its side 1 inch off the wall.
  OccupancyGrid g = test::FreeMap(200);
  test::FillBox(g, 0.0, 2.0, 5.08, 2.0 + kRes);  // one cell row whose top edge is at 2.0508 m
  const Fixture f(g);
  const double wall_top = 2.0 + 1.5 * kRes;  // upper edge of the occupied row (cells at 1 in)
  const double y_far = wall_top + 6.0 * kRes + 2.0 * kRes;
  const double y_near = wall_top + 5.0 * kRes;  // the triangle's base would overlap the wall
  EXPECT_TRUE(f.checker.SegmentFree({1.0, y_far}, {4.0, y_far}));
  EXPECT_FALSE(f.checker.SegmentFree({1.0, y_near}, {4.0, y_near}));
  EXPECT_EQ(f.checker.SegmentCollisions({1.0, 1.0}, {1.0, 3.0}).runs, 1);
}

TEST(Footprint, FreeRunEndsWhereTheSegmentCheckStartsToFail) {
  OccupancyGrid g = test::FreeMap(200);
  test::FillBox(g, 3.0, 1.0, 3.2, 4.0);  // a wall across the ray
  const Fixture f(g);
  const Vec2 a(1.0, 2.5);
  const Vec2 east(1.0, 0.0);
  const double run = f.checker.FreeRun(a, east, 10.0);
  // The robot's centre may come within its half base (+ margin) of the wall, no closer.
  EXPECT_NEAR(run, 3.0 - f.radii.band_m - a.x(), 2.0 * kRes);
  EXPECT_TRUE(f.checker.SegmentFree(a, a + (run - kRes) * east));
  EXPECT_FALSE(f.checker.SegmentFree(a, a + (run + kRes) * east));
  // Open ground up to the limit; the map's edge counts as blocked.
  EXPECT_DOUBLE_EQ(f.checker.FreeRun(a, Vec2(0.0, 1.0), 1.0), 1.0);
  EXPECT_LT(f.checker.FreeRun(a, Vec2(-1.0, 0.0), 10.0), a.x());
}

TEST(Footprint, TurningNearACornerDependsOnTheSweep) {
  // An obstacle 10 inches ahead of the robot: it may face away, but not swing its apex across.
  OccupancyGrid g = test::FreeMap(200);
  const Vec2 p(2.5, 2.5);
  test::FillBox(g, 2.5 + 10 * kRes, 2.5 - 1 * kRes, 2.5 + 14 * kRes, 2.5 + 1 * kRes);
  const Fixture f(g);
  EXPECT_TRUE(f.checker.TurnFree(p, kPi / 2, kPi));              // apex sweeps the far side
  EXPECT_FALSE(f.checker.TurnFree(p, kPi / 2, -kPi / 2 + 0.2));  // swings through the front
  EXPECT_FALSE(f.checker.TurnFree(p, 0.0, 0.0));                 // standing facing it
}

TEST(Footprint, ABoundedSegmentCheckIsExactBelowItsBound) {
  // A repair candidate that cannot beat the best is given up part way: below the bound the
  // answer must be the full one, at or above it only known to be at least the bound.
  ObstacleFieldSpec spec;
  spec.width = spec.height = 200;
  spec.rectangles = 8;
  Fixture f(MakeObstacleField(spec, 4));
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> coord(0.0, 200 * kRes);
  int cut = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 a(coord(rng), coord(rng)), b(coord(rng), coord(rng));
    const FootprintChecker::Hits full = f.checker.SegmentCollisions(a, b);
    const long bound = std::uniform_int_distribution<long>(0, 300000)(rng);
    const FootprintChecker::Hits part = f.checker.SegmentCollisionsBelow(a, b, bound);
    if (FootprintChecker::Score(full) < bound) {
      ASSERT_EQ(part.runs, full.runs) << k;
      ASSERT_EQ(part.cells, full.cells) << k;
    } else {
      ASSERT_GE(FootprintChecker::Score(part), bound) << k;
      ASSERT_LE(FootprintChecker::Score(part), FootprintChecker::Score(full)) << k;
      cut += FootprintChecker::Score(part) < FootprintChecker::Score(full);
    }
  }
  EXPECT_GT(cut, 100);  // the walks were cut short
}

}  // namespace
}  // namespace pe::planner
