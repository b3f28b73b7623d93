#include "agent/planner/evaluation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

using test::kRes;

// Footprint, clearance map and evaluator over one belief grid.
struct Bench {
  explicit Bench(const OccupancyGrid& g)
      : radii(FootprintRadii::For(shape, 0.005)),
        map(radii.outer_m, radii.band_m),
        checker(radii, map),
        evaluator(shape, checker, map) {
    map.Rebuild(g);
  }
  Path Make(std::initializer_list<Vec2> knots) {
    Path p;
    for (const Vec2& k : knots) p.knots[p.size++] = k;
    return p;
  }
  TriangleShape shape;
  FootprintRadii radii;
  ClearanceMap map;
  FootprintChecker checker;
  Evaluator evaluator;
};

constexpr double kApex = 12.0 * kRes;  // apex distance of the 18 x 12 in robot

TEST(Evaluation, StraightPathCostsItsLength) {
  Bench b(test::FreeMap());
  Evaluation eval(10.0, 0.5, 1.0, 2);
  Path p = b.Make({{1.0, 1.0}, {3.0, 1.0}});
  b.evaluator.Evaluate(p, 0.0, eval);  // already facing the goal
  EXPECT_FALSE(p.collides);
  EXPECT_DOUBLE_EQ(p.length_m, 2.0);
  EXPECT_DOUBLE_EQ(p.arc_m, 0.0);
  EXPECT_DOUBLE_EQ(p.cost, 2.0);
  // Facing north first: a quarter turn at the start, the apex travels 12 in * pi/2.
  b.evaluator.Evaluate(p, kPi / 2, eval);
  EXPECT_NEAR(p.arc_m, kApex * kPi / 2, 1e-12);
  EXPECT_NEAR(p.cost, 2.0 + 0.5 * kApex * kPi / 2, 1e-12);
}

TEST(Evaluation, OneTurnAddsItsArc) {
  Bench b(test::FreeMap());
  Evaluation eval(10.0, 0.5, 1.0, 2);
  Path p = b.Make({{1.0, 1.0}, {2.0, 1.0}, {2.0, 2.0}});
  b.evaluator.Evaluate(p, 0.0, eval);
  // F = 1 + 1 + A_w * (12 in * pi/2) = 2 + 0.5 * 0.478779 = 2.239389
  EXPECT_NEAR(p.knot_arc_m[0], 0.0, 1e-12);
  EXPECT_NEAR(p.knot_arc_m[1], 0.3048 * kPi / 2, 1e-12);
  EXPECT_NEAR(p.cost, 2.239389, 1e-6);
}

TEST(Evaluation, CollidingPathLosesItsLengthAndPaysPerCollision) {
  OccupancyGrid g = test::FreeMap();
  // A one-cell wall across the path at x = cell 78 (centre 1.9939 m).
  for (int iy = 0; iy < 200; ++iy) g.Set(78, iy, Cell::kOccupied);
  Bench b(g);
  Evaluation eval(10.0, 0.5, 1.0, 2);
  const double y = g.CellCenter(0, 40).y();
  Path p = b.Make({{1.0, y}, {3.0, y}});
  b.evaluator.Evaluate(p, 0.0, eval);
  EXPECT_TRUE(p.collides);
  EXPECT_EQ(p.collisions, 1);
  // Blocked cells: centres within 6.2 in + half a diagonal (0.707 in) of the wall's square, i.e.
  // |dx| - 0.5 < 6.907 cells: dx in [-7, 7], 15 cells. F = 0 (length zeroed) + 1 * C_w + P.
  EXPECT_NEAR(p.penetration_m, 15 * kRes, 1e-12);
  EXPECT_NEAR(p.cost, 10.0 + 15 * kRes, 1e-12);
  // Two crossings count two collisions.
  for (int iy = 0; iy < 200; ++iy) g.Set(110, iy, Cell::kOccupied);
  Bench b2(g);
  Path p2 = b2.Make({{1.0, y}, {4.0, y}});
  b2.evaluator.Evaluate(p2, 0.0, eval);
  EXPECT_EQ(p2.collisions, 2);
}

TEST(Evaluation, FeasibleRanksAboveInfeasibleWhateverTheWeights) {
  OccupancyGrid g = test::FreeMap();
  test::FillBox(g, 2.0, 0.0, 2.1, 3.0);
  Bench b(g);
  for (const double cw : {0.0, 1e-3, 10.0}) {
    for (const double aw : {-5.0, 0.0, 5.0}) {
      Evaluation eval(cw, aw, 0.0, 2);
      Path shortcut = b.Make({{1.0, 1.0}, {3.0, 1.0}});                        // through it
      Path detour = b.Make({{1.0, 1.0}, {1.5, 4.0}, {2.5, 4.0}, {3.0, 1.0}});  // around it
      b.evaluator.Evaluate(shortcut, 0.0, eval);
      b.evaluator.Evaluate(detour, 0.0, eval);
      ASSERT_TRUE(shortcut.collides);
      ASSERT_FALSE(detour.collides);
      EXPECT_TRUE(Better(detour, shortcut)) << cw << " " << aw;
      EXPECT_FALSE(Better(shortcut, detour));
    }
  }
}

TEST(Evaluation, FleeWeightRewardsAnEarlyTurn) {
  Bench b(test::FreeMap());
  Evaluation eval(10.0, 0.02, 1.0, 2);
  Path straight = b.Make({{1.0, 1.0}, {3.0, 1.0}});
  Path turning = b.Make({{1.0, 1.0}, {1.0, 1.6}, {3.0, 1.0}});
  b.evaluator.Evaluate(straight, 0.0, eval);
  b.evaluator.Evaluate(turning, 0.0, eval);
  EXPECT_TRUE(Better(straight, turning));
  eval.set_flee_weight(2.0);
  b.evaluator.Evaluate(straight, 0.0, eval);
  b.evaluator.Evaluate(turning, 0.0, eval);
  EXPECT_TRUE(Better(turning, straight));
  EXPECT_DOUBLE_EQ(eval.flee_weight(), 2.0);
}

// A behaviour adds its own term without touching the planner.
class PenaliseKnots : public Term {
 public:
  double Value(const Path& p) const override { return p.size; }
  std::string name() const override { return "knots"; }
};

TEST(Evaluation, BehaviourTermsAddAndRemove) {
  Bench b(test::FreeMap());
  Evaluation eval(10.0, 0.0, 1.0, 2);
  Path p = b.Make({{1.0, 1.0}, {3.0, 1.0}});
  const auto v0 = eval.version();
  const Evaluation::TermId id = eval.AddTerm(std::make_shared<PenaliseKnots>(), 0.25);
  EXPECT_GT(eval.version(), v0);
  b.evaluator.Evaluate(p, 0.0, eval);
  EXPECT_DOUBLE_EQ(p.cost, 2.0 + 0.25 * 2);
  eval.RemoveTerm(id);
  b.evaluator.Evaluate(p, 0.0, eval);
  EXPECT_DOUBLE_EQ(p.cost, 2.0);
}

TEST(Evaluation, MapChangesReachCachedSegments) {
  OccupancyGrid g = test::FreeMap();
  Bench b(g);
  Evaluation eval(10.0, 0.0, 1.0, 2);
  Path p = b.Make({{1.0, 1.0}, {3.0, 1.0}});
  b.evaluator.Evaluate(p, 0.0, eval);
  EXPECT_FALSE(p.collides);
  const CellIndex c = g.WorldToCell({2.0, 1.0});
  g.Set(c, Cell::kOccupied);
  const std::array<CellIndex, 1> fresh = {c};
  b.map.MarkOccupied(fresh);
  b.evaluator.Evaluate(p, 0.0, eval);
  EXPECT_TRUE(p.collides);
}

// The caches keep entries that a map change did not reach: whatever the changes, a cached answer
// equals a fresh check, and entries far from the changes keep serving.
TEST(Evaluation, CachedChecksEqualFreshOnesWhileTheMapGrows) {
  OccupancyGrid g = test::FreeMap();
  Bench b(g);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.3, g.width_m() - 0.3);
  std::uniform_real_distribution<double> ua(-kPi, kPi);
  std::vector<std::pair<Vec2, Vec2>> segments;
  for (int i = 0; i < 60; ++i) {
    const Vec2 a(u(rng), u(rng));
    const Vec2 b2 =
        a + (0.2 + 2.0 * (rng() % 100) / 100.0) * Vec2(std::cos(ua(rng)), std::sin(ua(rng)));
    segments.push_back({a, b2});
  }
  int blocked = 0;
  for (int round = 0; round < 200; ++round) {
    // A few new obstacle cells somewhere, as the mapping task adds them.
    std::vector<CellIndex> fresh;
    for (int k = 0; k < 3; ++k) {
      const CellIndex c = g.WorldToCell({u(rng), u(rng)});
      if (g.At(c) == Cell::kOccupied) continue;
      g.Set(c, Cell::kOccupied);
      fresh.push_back(c);
    }
    b.map.MarkOccupied(fresh);
    for (int k = 0; k < 20; ++k) {
      const auto& [a, e] = segments[rng() % segments.size()];
      const FootprintChecker::Hits want = b.checker.SegmentCollisions(a, e);
      const FootprintChecker::Hits got = b.evaluator.SegmentCollisions(a, e);
      ASSERT_EQ(got.runs, want.runs) << "round " << round;
      ASSERT_EQ(got.cells, want.cells) << "round " << round;
      blocked += want.runs > 0;
      const double h_in = ua(rng);
      Path turn = b.Make({a, e});
      Evaluation eval(10.0, 1.0, 1.0, 2);
      b.evaluator.Evaluate(turn, h_in, eval);
      // Knot 0 is where the robot stands: the exact check settles a conservative failure there.
      const double h = SegmentHeading(turn, 0, h_in);
      const StartFootprint start(b.shape, b.checker, b.map);
      ASSERT_EQ(turn.first_blocked_turn == 0,
                !b.checker.TurnFree(a, h_in, h) && !start.TurnFree(a, h_in, h))
          << "round " << round;
    }
  }
  EXPECT_GT(blocked, 100) << "the obstacles should reach many segments";
  EXPECT_GT(b.evaluator.counters().segment_hits, 1000u) << "the cache should keep serving";
}

}  // namespace
}  // namespace pe::planner
