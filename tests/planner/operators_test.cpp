#include "agent/planner/operators.hpp"

#include <gtest/gtest.h>

#include "agent/planner/evaluation.hpp"
#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

using test::kRes;

struct World {
  explicit World(const OccupancyGrid& g)
      : grid(g),
        radii(FootprintRadii::For(shape, settings.clearance_margin_m)),
        map(radii.outer_m, radii.band_m),
        checker(radii, map),
        evaluator(shape, checker, map),
        eval(10.0, 0.0, 1.0, 2),
        rng(5) {
    map.Rebuild(grid);
    ctx = {&settings,
           &checker,
           &map,
           Vec2(radii.band_m, radii.band_m),
           Vec2(g.width_m() - radii.band_m, g.height_m() - radii.band_m),
           &rng};
  }
  Path Make(std::initializer_list<Vec2> knots) {
    Path p;
    for (const Vec2& k : knots) p.knots[p.size++] = k;
    evaluator.Evaluate(p, 0.0, eval);
    return p;
  }
  OccupancyGrid grid;
  PlannerSettings settings;
  TriangleShape shape;
  FootprintRadii radii;
  ClearanceMap map;
  FootprintChecker checker;
  Evaluator evaluator;
  Evaluation eval;
  std::mt19937_64 rng;
  OperatorContext ctx;
};

// What every operator must keep.
void ExpectEndsAndBounds(const Path& before, const Path& after, const OperatorContext& ctx) {
  ASSERT_GE(after.size, 2);
  ASSERT_LE(after.size, ctx.settings->max_knots);
  EXPECT_EQ(after.start(), before.start());
  EXPECT_EQ(after.goal(), before.goal());
  for (int i = 1; i + 1 < after.size; ++i) {
    EXPECT_EQ(ctx.Clamp(after.knots[i]), after.knots[i]) << "knot " << i << " out of bounds";
  }
}

TEST(Operators, InsertAddsOneKnotNearASegment) {
  World w(test::FreeMap());
  const Path p = w.Make({{1.0, 1.0}, {2.0, 1.0}, {4.0, 3.0}});
  for (int t = 0; t < 50; ++t) {
    Path c = p;
    ASSERT_TRUE(InsertKnot(c, w.ctx));
    ExpectEndsAndBounds(p, c, w.ctx);
    EXPECT_EQ(c.size, p.size + 1);
  }
  Path full = p;
  w.settings.max_knots = 3;
  EXPECT_FALSE(InsertKnot(full, w.ctx));
  EXPECT_EQ(full.size, 3);
}

TEST(Operators, DeleteRemovesOneInteriorKnot) {
  World w(test::FreeMap());
  const Path p = w.Make({{1.0, 1.0}, {2.0, 1.0}, {3.0, 2.0}, {4.0, 3.0}});
  Path c = p;
  ASSERT_TRUE(DeleteKnot(c, w.ctx));
  ExpectEndsAndBounds(p, c, w.ctx);
  EXPECT_EQ(c.size, 3);
  EXPECT_TRUE(c.knots[1] == p.knots[1] || c.knots[1] == p.knots[2]);
  Path two = w.Make({{1.0, 1.0}, {4.0, 3.0}});
  EXPECT_FALSE(DeleteKnot(two, w.ctx));
}

TEST(Operators, PerturbMovesOneKnotBySmallOrLargeSteps) {
  World w(test::FreeMap());
  const Path p = w.Make({{1.0, 1.0}, {2.5, 2.5}, {4.0, 1.0}});
  double small_sum = 0.0, large_sum = 0.0;
  for (int t = 0; t < 200; ++t) {
    Path s = p, l = p;
    ASSERT_TRUE(PerturbKnot(s, w.settings.small_step_m, w.ctx));
    ASSERT_TRUE(PerturbKnot(l, w.settings.large_step_m, w.ctx));
    ExpectEndsAndBounds(p, s, w.ctx);
    ExpectEndsAndBounds(p, l, w.ctx);
    EXPECT_EQ(s.size, p.size);
    small_sum += (s.knots[1] - p.knots[1]).norm();
    large_sum += (l.knots[1] - p.knots[1]).norm();
  }
  // Mean step of a 2-D Gaussian: sigma * sqrt(pi/2).
  EXPECT_NEAR(small_sum / 200, w.settings.small_step_m * 1.2533, 0.3 * w.settings.small_step_m);
  EXPECT_GT(large_sum, 5.0 * small_sum);
}

TEST(Operators, PerturbKeepsKnotsInsideTheMap) {
  World w(test::FreeMap(100));
  const Path p = w.Make({{0.5, 0.5}, {0.2, 2.4}, {2.0, 2.0}});
  for (int t = 0; t < 100; ++t) {
    Path c = p;
    ASSERT_TRUE(PerturbKnot(c, 5.0, w.ctx));
    ExpectEndsAndBounds(p, c, w.ctx);
  }
}

TEST(Operators, SwapExchangesTwoAdjacentInteriorKnots) {
  World w(test::FreeMap());
  const Path p = w.Make({{1.0, 1.0}, {2.0, 1.0}, {3.0, 2.0}, {4.0, 3.0}});
  Path c = p;
  ASSERT_TRUE(SwapKnots(c, w.ctx));
  ExpectEndsAndBounds(p, c, w.ctx);
  EXPECT_EQ(c.knots[1], p.knots[2]);
  EXPECT_EQ(c.knots[2], p.knots[1]);
  Path one = w.Make({{1.0, 1.0}, {2.0, 1.0}, {4.0, 3.0}});
  EXPECT_FALSE(SwapKnots(one, w.ctx));
}

TEST(Operators, SmoothMovesACornerTowardsItsNeighboursAndShortensThePath) {
  World w(test::FreeMap());
  const Path p = w.Make({{1.0, 1.0}, {2.0, 3.0}, {3.0, 1.0}});
  for (int t = 0; t < 50; ++t) {
    Path c = p;
    ASSERT_TRUE(SmoothCorner(c, w.ctx));
    ExpectEndsAndBounds(p, c, w.ctx);
    w.evaluator.Evaluate(c, 0.0, w.eval);
    EXPECT_LT(c.length_m, p.length_m);
    EXPECT_NEAR(c.knots[1].x(), 2.0, 1e-12);  // straight towards the midpoint (2, 1)
    EXPECT_LT(c.knots[1].y(), 3.0);
    EXPECT_GE(c.knots[1].y(), 1.0);
  }
}

TEST(Operators, CrossoverJoinsAHeadAndATail) {
  World w(test::FreeMap());
  const Path a = w.Make({{1.0, 1.0}, {1.5, 2.0}, {2.0, 3.0}, {4.0, 4.0}});
  const Path b = w.Make({{1.0, 1.0}, {3.0, 1.5}, {3.5, 2.5}, {4.0, 4.0}});
  for (int t = 0; t < 50; ++t) {
    Path c;
    ASSERT_TRUE(Crossover(a, b, c, w.ctx));
    ExpectEndsAndBounds(a, c, w.ctx);
    // Every knot comes from a parent; the head from a, in order.
    int from_a = 0;
    while (from_a < c.size && from_a < a.size - 1 && c.knots[from_a] == a.knots[from_a]) ++from_a;
    ASSERT_GE(from_a, 1);
    for (int k = from_a; k < c.size; ++k) {
      const Vec2& q = c.knots[k];
      EXPECT_TRUE(q == b.knots[1] || q == b.knots[2] || q == b.knots[3]) << k;
    }
    for (int k = 1; k < c.size; ++k) EXPECT_NE(c.knots[k], c.knots[k - 1]);
  }
}

TEST(Operators, RepairPushesAKnotOffTheObstacle) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.4, 2.0, 2.6, 3.0);  // a short wall across the straight line
  World w(g);
  const Path p = w.Make({{1.0, 2.5}, {4.0, 2.5}});
  ASSERT_TRUE(p.collides);
  Path c = p;
  ASSERT_TRUE(RepairCollision(c, w.ctx));
  ExpectEndsAndBounds(p, c, w.ctx);
  EXPECT_EQ(c.size, 3);
  EXPECT_TRUE(c.repair.active);
  w.evaluator.Evaluate(c, 0.0, w.eval);
  EXPECT_FALSE(c.collides);
  // Off the wall's end, above or below.
  EXPECT_TRUE(c.knots[1].y() > 3.0 || c.knots[1].y() < 2.0);
  Path free_path = w.Make({{1.0, 1.0}, {4.0, 1.0}});
  EXPECT_FALSE(RepairCollision(free_path, w.ctx));
}

TEST(Operators, ProgressiveRepairPushesFurtherTheSameWay) {
  // The wall is known a bit at a time: each repair starts where the last one left off.
  OccupancyGrid g = test::FreeMap(300);
  test::FillBox(g, 2.4, 2.3, 2.6, 2.7);
  World w(g);
  Path p = w.Make({{1.0, 2.5}, {4.0, 2.5}});
  ASSERT_TRUE(RepairCollision(p, w.ctx));
  w.evaluator.Evaluate(p, 0.0, w.eval);
  ASSERT_FALSE(p.collides);
  const RepairMemory first = p.repair;
  const double side = first.direction.y() > 0 ? 1.0 : -1.0;
  // More of the wall is revealed on the side the knot went.
  if (side > 0) {
    test::FillBox(w.grid, 2.4, 2.3, 2.6, 3.6);
  } else {
    test::FillBox(w.grid, 2.4, 1.4, 2.6, 2.7);
    // (mirror of the other side)
  }
  w.map.Rebuild(w.grid);
  w.evaluator.Evaluate(p, 0.0, w.eval);
  ASSERT_TRUE(p.collides);
  ASSERT_TRUE(RepairCollision(p, w.ctx));
  EXPECT_EQ(p.repair.direction, first.direction);
  EXPECT_EQ(p.repair.anchor, first.anchor);
  EXPECT_GE(p.repair.distance_m, first.distance_m * w.settings.repair_growth - 1e-12);
  EXPECT_EQ(p.repair.attempts, 2);
  EXPECT_EQ(p.size, 3);  // the same knot moved, no new one
  w.evaluator.Evaluate(p, 0.0, w.eval);
  EXPECT_FALSE(p.collides) << p.knots[1].transpose() << " dir " << first.direction.transpose()
                           << " d " << first.distance_m << " -> " << p.repair.distance_m
                           << " anchor " << first.anchor.transpose() << " seg "
                           << p.first_blocked_segment << " turn " << p.first_blocked_turn;
}

TEST(Operators, RepairOfABlockedTurnMovesTheKnotUphill) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.0, 2.0, 2.1, 2.1);
  World w(g);
  // Arriving facing the block 10 in ahead (the apex is in the way), then turning north.
  Path p = w.Make({{1.0, 2.05}, {1.75, 2.05}, {1.75, 3.5}});
  ASSERT_TRUE(p.collides);
  ASSERT_EQ(p.first_blocked_segment, -1);
  ASSERT_EQ(p.first_blocked_turn, 1);
  ASSERT_TRUE(RepairCollision(p, w.ctx));
  EXPECT_LT(p.knots[1].x(), 1.75);  // backed off, away from the block
  EXPECT_GE(w.map.ClearanceLowerBound(p.knots[1]), w.radii.outer_m);
  w.evaluator.Evaluate(p, 0.0, w.eval);
  EXPECT_EQ(p.first_blocked_turn, -1);
}

TEST(Operators, TightenPullsACornerTowardsTheChordAndKeepsThePathFree) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.4, 1.5, 2.6, 2.6);  // the path bends over this wall, far too high
  World w(g);
  const Path p = w.Make({{1.0, 2.0}, {2.5, 4.0}, {4.0, 2.0}});
  ASSERT_FALSE(p.collides);
  Path c = p;
  int moved = 0;
  for (int t = 0; t < 20; ++t) {
    if (!TightenKnot(c, w.ctx)) continue;
    ExpectEndsAndBounds(p, c, w.ctx);
    w.evaluator.Evaluate(c, 0.0, w.eval);
    ASSERT_FALSE(c.collides);
    ++moved;
  }
  EXPECT_GT(moved, 0);
  ASSERT_EQ(c.size, 3);  // the wall is still in the way: the corner stays
  // Pulled down close to the wall's top (2.6 m + the turn radius of ~0.3 m), well below 4 m.
  EXPECT_LT(c.knots[1].y(), 3.3);
  EXPECT_GT(c.knots[1].y(), 2.6);
  EXPECT_LT(c.length_m, p.length_m - 1.0);
}

TEST(Operators, TightenDropsAKnotWhoseNeighboursSeeEachOther) {
  World w(test::FreeMap());
  const Path p = w.Make({{1.0, 1.0}, {2.0, 3.0}, {3.0, 1.0}});
  Path c = p;
  ASSERT_TRUE(TightenKnot(c, w.ctx));
  EXPECT_EQ(c.size, 2);
  Path colliding = p;
  colliding.collides = true;
  EXPECT_FALSE(TightenKnot(colliding, w.ctx));  // only feasible paths are tightened
}

TEST(Operators, FlipCarriesACornerAcrossItsObstacleToTheOtherWayRound) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.2, 2.2, 2.8, 2.8);  // a box; the path goes over it
  World w(g);
  const Path p = w.Make({{1.0, 2.5}, {2.5, 3.4}, {4.0, 2.5}});
  ASSERT_FALSE(p.collides);
  Path c = p;
  ASSERT_TRUE(FlipKnot(c, w.ctx));
  ExpectEndsAndBounds(p, c, w.ctx);
  w.evaluator.Evaluate(c, 0.0, w.eval);
  EXPECT_FALSE(c.collides);
  // Now under the box: some knot below its bottom edge, none above its top.
  double min_y = 10.0, max_y = 0.0;
  for (int i = 1; i + 1 < c.size; ++i) {
    min_y = std::min(min_y, c.knots[i].y());
    max_y = std::max(max_y, c.knots[i].y());
  }
  EXPECT_LT(min_y, 2.2);
  EXPECT_LT(max_y, 2.8);
  // Nothing to cross on a free map.
  World free_world(test::FreeMap());
  Path straight = free_world.Make({{1.0, 2.5}, {2.5, 3.4}, {4.0, 2.5}});
  EXPECT_FALSE(FlipKnot(straight, free_world.ctx));
}

// A wall across the whole map, 1 m thick, with a channel through it that the robot can drive along
// but not turn in (0.5 m wide: more than its base plus the 5 cm margins, less than its turning
// disc).
OccupancyGrid ChannelMap() {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.0, 0.0, 3.0, 2.25);
  test::FillBox(g, 2.0, 2.75, 3.0, 5.08);
  return g;
}

TEST(Operators, RepairThreadsAPassageTooNarrowToTurnIn) {
  World w(ChannelMap());
  const Vec2 mid(2.5, 2.5);
  ASSERT_GE(w.map.ClearanceLowerBound(mid), w.radii.band_m);   // passable
  ASSERT_LT(w.map.ClearanceLowerBound(mid), w.radii.outer_m);  // but no room to turn
  // The straight line meets the wall below the channel; no single knot leads through it.
  const Path p = w.Make({{1.0, 1.5}, {4.0, 1.5}});
  ASSERT_TRUE(p.collides);
  Path c = p;
  ASSERT_TRUE(RepairCollision(c, w.ctx));
  ExpectEndsAndBounds(p, c, w.ctx);
  w.evaluator.Evaluate(c, 0.0, w.eval);
  EXPECT_FALSE(c.collides);
  // One segment threads the channel, from a knot in front of the wall to one behind it, both
  // where the robot can turn.
  int threads = -1;
  for (int i = 0; i + 1 < c.size; ++i) {
    if (c.knots[i].x() < 2.0 && c.knots[i + 1].x() > 3.0) threads = i;
  }
  ASSERT_GE(threads, 1) << "no interior knot in front of the wall";
  ASSERT_LT(threads + 1, c.size - 1) << "no interior knot behind the wall";
  for (const int i : {threads, threads + 1}) {
    EXPECT_GE(w.map.ClearanceLowerBound(c.knots[i]), w.radii.outer_m) << "knot " << i;
  }
}

TEST(Operators, WalkBuildsFeasiblePathsThroughANarrowPassage) {
  World w(ChannelMap());
  const Path p = w.Make({{1.0, 1.0}, {4.0, 4.0}});
  int built = 0;
  for (int t = 0; t < 30; ++t) {
    Path c = p;
    if (!WalkPath(c, w.ctx)) {
      EXPECT_EQ(c.size, p.size);  // unchanged when it fails
      continue;
    }
    ++built;
    ExpectEndsAndBounds(p, c, w.ctx);
    w.evaluator.Evaluate(c, 0.0, w.eval);
    EXPECT_FALSE(c.collides) << "walk " << t;
    // The channel is the only way: some segment runs along it.
    bool through = false;
    for (int i = 0; i + 1 < c.size; ++i)
      through |= c.knots[i].x() < 2.0 && c.knots[i + 1].x() > 3.0;
    EXPECT_TRUE(through) << "walk " << t;
  }
  EXPECT_GE(built, 10);
}

TEST(Operators, WalkGoesEveryWayRoundAnObstacle) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.0, 2.0, 3.0, 3.0);  // a box on the straight line
  World w(g);
  const Path p = w.Make({{1.0, 1.0}, {4.0, 4.0}});
  int above = 0, below = 0;
  for (int t = 0; t < 40; ++t) {
    Path c = p;
    if (!WalkPath(c, w.ctx)) continue;
    w.evaluator.Evaluate(c, 0.0, w.eval);
    ASSERT_FALSE(c.collides);
    // Which side of the diagonal the path passes the box on.
    double side = 0.0;
    for (int i = 1; i + 1 < c.size; ++i) side += c.knots[i].y() - c.knots[i].x();
    above += side > 0;
    below += side < 0;
  }
  EXPECT_GT(above, 0);
  EXPECT_GT(below, 0);
}

TEST(Operators, WalkFailsWithoutChangingThePathWhenTheGoalIsWalledOff) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 3.0, 3.0, 4.6, 3.1);
  test::FillBox(g, 3.0, 4.5, 4.6, 4.6);
  test::FillBox(g, 3.0, 3.0, 3.1, 4.6);
  test::FillBox(g, 4.5, 3.0, 4.6, 4.6);
  World w(g);
  const Path p = w.Make({{1.0, 1.0}, {3.8, 3.8}});
  for (int t = 0; t < 5; ++t) {
    Path c = p;
    EXPECT_FALSE(WalkPath(c, w.ctx));
    EXPECT_EQ(c.size, p.size);
    EXPECT_EQ(c.knots[1], p.knots[1]);
  }
}

TEST(Operators, ShortcutDropsKnotsThatAreNotNeeded) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.4, 1.0, 2.6, 2.6);
  World w(g);
  // A zig-zag over the wall: only the knot that clears the wall is needed.
  Path p = w.Make({{1.0, 2.0}, {1.5, 3.5}, {2.0, 1.0}, {2.5, 3.2}, {3.0, 1.2}, {4.0, 2.0}});
  ASSERT_TRUE(Shortcut(p, w.ctx));
  w.evaluator.Evaluate(p, 0.0, w.eval);
  EXPECT_FALSE(w.checker.SegmentFree(p.knots[0], p.goal()));
  for (int i = 0; i + 1 < p.size; ++i)
    EXPECT_TRUE(w.checker.SegmentFree(p.knots[i], p.knots[i + 1]));
  EXPECT_LE(p.size, 4);
}

}  // namespace
}  // namespace pe::planner
