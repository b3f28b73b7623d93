#include "agent/planner/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "agent/planner/obstacle_field.hpp"
#include "tests/planner/test_maps.hpp"

namespace pe::planner {
namespace {

using test::kRes;

// Samples the robot along the path as the planner's motion model drives it (turn at each knot,
// then straight) and checks the exact triangle against the grid.
bool PathHitsGrid(const OccupancyGrid& g, const Path& p, double start_heading) {
  const TriangleShape shape;
  double h = start_heading;
  for (int i = 0; i + 1 < p.size; ++i) {
    const Vec2 a = p.knots[i], b = p.knots[i + 1];
    const Vec2 d = b - a;
    if (d.norm() < 1e-12) continue;
    const double h_next = std::atan2(d.y(), d.x());
    const double turn = WrapAngle(h_next - h);
    for (int k = 0; k <= 36; ++k) {
      if (TriangleHitsOccupied(g, TriangleVertices({a.x(), a.y(), h + turn * k / 36.0}, shape))) {
        return true;
      }
    }
    const int steps = static_cast<int>(d.norm() / (0.5 * kRes)) + 1;
    for (int k = 0; k <= steps; ++k) {
      const Vec2 q = a + d * (static_cast<double>(k) / steps);
      if (TriangleHitsOccupied(g, TriangleVertices({q.x(), q.y(), h_next}, shape))) return true;
    }
    h = h_next;
  }
  return false;
}

TEST(Planner, FindsAFeasiblePathAroundABoxThatReallyIsFree) {
  OccupancyGrid g = test::FreeMap(250);
  test::FillBox(g, 2.5, 1.5, 3.5, 4.8);
  Planner planner(PlannerSettings{}, TriangleShape{}, 1);
  planner.SetStart({1.0, 3.0, 0.0});
  planner.SetGoal({5.5, 3.0});
  planner.RunCycles(g, 0);
  ASSERT_TRUE(planner.HasPath());
  planner.RunCycles(g, 5000);
  ASSERT_TRUE(planner.BestFeasible());
  EXPECT_FALSE(PathHitsGrid(g, planner.Best(), 0.0));
  // Around the box, 0.31 m (apex radius) off its corners: about 6.05 m below it, 6.5 m above it;
  // the straight line would be 4.5 m.
  EXPECT_GT(planner.Best().length_m, 5.9);
  EXPECT_LT(planner.Best().length_m, 6.65);
}

TEST(Planner, ProgressiveRepairGetsOutOfAUShapeRevealedBitByBit) {
  // A U opening towards the robot, between it and the goal. The belief starts empty and gains a
  // few of the U's cells each planning cycle, nearest the straight line first, as if the robot's
  // sensors were discovering it.
  const int n = 300;
  OccupancyGrid truth = test::FreeMap(n);
  test::FillBox(truth, 4.0, 2.4, 4.1, 5.2);  // bottom of the U (across the straight line)
  test::FillBox(truth, 2.8, 2.4, 4.1, 2.5);  // lower arm
  test::FillBox(truth, 2.8, 5.1, 4.1, 5.2);  // upper arm
  std::vector<CellIndex> u;
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      if (truth.At(ix, iy) == Cell::kOccupied) u.push_back({ix, iy});
    }
  }
  const Vec2 centre(4.05, 3.8);
  std::sort(u.begin(), u.end(), [&](const CellIndex& a, const CellIndex& b) {
    return (truth.CellCenter(a) - centre).norm() < (truth.CellCenter(b) - centre).norm();
  });
  OccupancyGrid belief = test::FreeMap(n);
  Planner planner(PlannerSettings{}, TriangleShape{}, 3);
  planner.SetStart({1.5, 3.8, 0.0});
  planner.SetGoal({6.5, 3.8});
  planner.RunCycles(belief, 200);  // settles on the straight line: nothing known yet
  ASSERT_TRUE(planner.BestFeasible());
  int revealed = 0;
  int infeasible_cycles = 0;
  while (revealed < static_cast<int>(u.size())) {
    const int end = std::min<int>(revealed + 3, static_cast<int>(u.size()));
    const std::span<const CellIndex> fresh(u.data() + revealed, end - revealed);
    for (const CellIndex& c : fresh) belief.Set(c, Cell::kOccupied);
    planner.NotifyOccupied(fresh);
    revealed = end;
    planner.RunCycles(belief, 2);
    infeasible_cycles += !planner.BestFeasible();
  }
  // Once all of it is known, a little more planning is enough.
  planner.RunCycles(belief, 2000);
  ASSERT_TRUE(planner.BestFeasible());
  EXPECT_FALSE(PathHitsGrid(truth, planner.Best(), 0.0));
  // It went around an arm's end, not through the bottom.
  double y_extreme = 0.0;
  for (int i = 0; i < planner.Best().size; ++i) {
    y_extreme = std::max(y_extreme, std::abs(planner.Best().knots[i].y() - 3.8));
  }
  EXPECT_GT(y_extreme, 1.4);
  // The repair operator did work here, with remembered (progressive) pushes.
  const PlannerStats stats = planner.stats();
  EXPECT_GT(stats.op_improvements[static_cast<int>(Op::kRepair)], 0u);
  EXPECT_GT(stats.progressive_improvements, 0u)
      << "progressive repairs " << stats.progressive_repairs << ", repairs "
      << stats.op_uses[static_cast<int>(Op::kRepair)] << " improving "
      << stats.op_improvements[static_cast<int>(Op::kRepair)] << ", infeasible cycles "
      << infeasible_cycles << " of " << u.size() / 3;
  RecordProperty("infeasible_cycles_while_revealing", infeasible_cycles);
  RecordProperty("progressive_improvements", static_cast<int>(stats.progressive_improvements));
}

TEST(Planner, RetargetingKeepsThePopulation) {
  OccupancyGrid g = test::FreeMap(250);
  test::FillBox(g, 2.5, 1.5, 3.5, 4.8);
  Planner planner(PlannerSettings{}, TriangleShape{}, 2);
  planner.SetStart({1.0, 3.0, 0.0});
  planner.SetGoal({5.5, 3.0});
  planner.RunCycles(g, 2000);
  const std::vector<Path> before(planner.population().begin(), planner.population().end());
  planner.SetGoal({5.5, 1.0});
  const auto after = planner.population();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) {
    ASSERT_EQ(after[i].size, before[i].size);
    for (int k = 0; k + 1 < before[i].size; ++k) EXPECT_EQ(after[i].knots[k], before[i].knots[k]);
    EXPECT_EQ(after[i].goal(), Vec2(5.5, 1.0));
  }
  planner.RunCycles(g, 2000);
  EXPECT_TRUE(planner.BestFeasible());
  EXPECT_EQ(planner.Best().goal(), Vec2(5.5, 1.0));
}

TEST(Planner, TheStartFollowsTheRobotAndPassedKnotsDropOut) {
  OccupancyGrid g = test::FreeMap(250);
  test::FillBox(g, 2.5, 1.5, 3.5, 4.8);
  Planner planner(PlannerSettings{}, TriangleShape{}, 4);
  planner.SetStart({1.0, 3.0, 0.0});
  planner.SetGoal({5.5, 3.0});
  planner.RunCycles(g, 3000);
  ASSERT_TRUE(planner.BestFeasible());
  const Path before = planner.Best();
  ASSERT_GE(before.size, 3);
  // The robot moves half way to the first knot: only the start changes.
  const Vec2 half = 0.5 * (before.knots[0] + before.knots[1]);
  planner.SetStart({half.x(), half.y(), 0.3});
  EXPECT_EQ(planner.Best().size, before.size);
  EXPECT_EQ(planner.Best().knots[0], half);
  EXPECT_EQ(planner.Best().knots[1], before.knots[1]);
  // It reaches the first knot: the knot drops out, the rest stays.
  const Vec2 at = before.knots[1] + Vec2(0.02, 0.0);
  planner.SetStart({at.x(), at.y(), 0.3});
  EXPECT_EQ(planner.Best().size, before.size - 1);
  EXPECT_EQ(planner.Best().knots[0], at);
  EXPECT_EQ(planner.Best().knots[1], before.knots[2]);
}

TEST(Planner, SameSeedSamePathsDifferentSeedDifferentSearch) {
  ObstacleFieldSpec spec;
  spec.width = spec.height = 300;
  spec.rectangles = 10;
  spec.keep_clear = {Vec2(0.8, 0.8), Vec2(6.8, 6.8)};
  const OccupancyGrid g = MakeObstacleField(spec, 9);
  const auto run = [&](std::uint64_t seed) {
    Planner planner(PlannerSettings{}, TriangleShape{}, seed);
    planner.SetStart({0.8, 0.8, 0.0});
    planner.SetGoal({6.8, 6.8});
    planner.RunCycles(g, 3000);
    return planner.Best();
  };
  const Path a = run(7), b = run(7), c = run(8);
  ASSERT_EQ(a.size, b.size);
  for (int k = 0; k < a.size; ++k) EXPECT_EQ(a.knots[k], b.knots[k]);
  EXPECT_EQ(a.cost, b.cost);
  bool differs = a.size != c.size;
  for (int k = 0; !differs && k < a.size; ++k) differs = a.knots[k] != c.knots[k];
  EXPECT_TRUE(differs);
}

TEST(Planner, RaisingTheFleeWeightMakesThePlannerPreferTheSharplyTurningPath) {
  const OccupancyGrid g = test::FreeMap(300);
  const auto early_turn = [&](double flee_weight) {
    Planner planner(PlannerSettings{}, TriangleShape{}, 5);
    planner.SetStart({2.0, 3.8, 0.0});  // facing the goal
    planner.SetGoal({6.0, 3.8});
    planner.evaluation().set_flee_weight(flee_weight);
    planner.RunCycles(g, 3000);
    EXPECT_TRUE(planner.BestFeasible());
    const Path& best = planner.Best();
    return best.knot_arc_m[0] + (best.size > 2 ? best.knot_arc_m[1] : 0.0);
  };
  const double calm = early_turn(0.0);
  const double fleeing = early_turn(2.0);
  const double apex = TriangleShape{}.apex_distance_m();
  EXPECT_LT(calm, apex * 0.1);         // about straight on
  EXPECT_GT(fleeing, apex * kPi / 2);  // at least a quarter turn at once
}

TEST(Planner, NotifiedObstaclesReachThePopulationAtOnce) {
  OccupancyGrid belief = test::FreeMap(250);
  Planner planner(PlannerSettings{}, TriangleShape{}, 6);
  planner.SetStart({1.0, 3.0, 0.0});
  planner.SetGoal({5.5, 3.0});
  planner.RunCycles(belief, 500);
  ASSERT_TRUE(planner.BestFeasible());
  std::vector<CellIndex> wall;
  for (int iy = 0; iy < 250; ++iy) {
    const double y = belief.CellCenter(0, iy).y();
    if (y < 1.5 || y > 4.5) continue;
    const CellIndex c = belief.WorldToCell({3.2, y});
    belief.Set(c, Cell::kOccupied);
    wall.push_back(c);
  }
  const Path before = planner.Best();
  ASSERT_TRUE(PathHitsGrid(belief, before, 0.0));  // the wall cuts the old best
  planner.NotifyOccupied(wall);
  planner.RunCycles(belief, 0);  // re-evaluation only
  // Every path is judged against the new wall at once: the old best now collides, and any path
  // still called feasible (niching may hold one that already went round) really is.
  int colliding = 0;
  for (const Path& p : planner.population()) {
    colliding += p.collides;
    if (!p.collides) {
      EXPECT_FALSE(PathHitsGrid(belief, p, 0.0));
    }
  }
  EXPECT_GT(colliding, 0);
  EXPECT_FALSE(planner.BestFeasible() && planner.Best().length_m == before.length_m);
  planner.RunCycles(belief, 4000);
  EXPECT_TRUE(planner.BestFeasible());
  EXPECT_FALSE(PathHitsGrid(belief, planner.Best(), 0.0));
}

TEST(Planner, RealTimeBudgetStopsWhenTold) {
  const OccupancyGrid g = test::FreeMap(100);
  Planner planner(PlannerSettings{}, TriangleShape{}, 1);
  planner.SetStart({0.5, 0.5, 0.0});
  planner.SetGoal({2.0, 2.0});
  int calls = 0;
  planner.RunUntil(g, [&] { return ++calls > 10; });
  EXPECT_EQ(planner.stats().cycles, 80u);  // 8 cycles between checks
}

void ExpectRejectedNaming(const PlannerSettings& s, const std::string& field) {
  try {
    Planner planner(s, TriangleShape{}, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Planner, BadSettingsAreReportedByName) {
  PlannerSettings s;
  s.population = 1;
  ExpectRejectedNaming(s, "population");
}

TEST(Planner, WalksTakeTheirSetShareOfCycles) {
  OccupancyGrid g = test::FreeMap(200);
  test::FillBox(g, 2.0, 1.5, 3.0, 3.5);
  for (const double share : {0.0, 0.1}) {
    PlannerSettings s;
    s.walk_probability = share;
    Planner planner(s, TriangleShape{}, 3);
    planner.SetStart({1.0, 2.5, 0.0});
    planner.SetGoal({4.0, 2.5});
    planner.RunCycles(g, 4000);
    const PlannerStats st = planner.stats();
    const auto walks = static_cast<double>(st.op_uses[static_cast<int>(Op::kWalk)]);
    // Binomial: 4000 * 0.1 = 400 +- 19 (one sigma).
    EXPECT_NEAR(walks, 4000 * share, 80.0) << "share " << share;
    double sum = 0.0;
    for (const double p : st.op_probability) sum += p;
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_DOUBLE_EQ(st.op_probability[static_cast<int>(Op::kWalk)], share);
    EXPECT_TRUE(planner.BestFeasible());
  }
  PlannerSettings bad;
  bad.walk_probability = 0.6;
  ExpectRejectedNaming(bad, "walk_probability");
}

// A box in the middle of the way with two nearly equal ways round: the population must keep both
// (niches), not converge on one.
TEST(Planner, KeepsBothWaysRoundAnObstacle) {
  OccupancyGrid g = test::FreeMap(250);
  test::FillBox(g, 2.8, 2.0, 3.5, 4.35);  // a little below the middle: below is slightly shorter
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Planner planner(PlannerSettings{}, TriangleShape{}, seed);
    planner.SetStart({1.0, 3.2, 0.0});
    planner.SetGoal({5.5, 3.2});
    planner.RunCycles(g, 5000);
    ASSERT_TRUE(planner.BestFeasible());
    int above = 0, below = 0;
    for (const Path& p : planner.population()) {
      if (p.collides) continue;
      bool up = false, down = false;
      for (int i = 1; i + 1 < p.size; ++i) {
        up |= p.knots[i].y() > 4.35;
        down |= p.knots[i].y() < 2.0;
      }
      above += up && !down;
      below += down && !up;
    }
    EXPECT_GT(above, 0) << "seed " << seed;
    EXPECT_GT(below, 0) << "seed " << seed;
  }
}

// A long wall from the bottom edge to near the top, with the goal behind it: repair and flips must
// find the way over its end.
TEST(Planner, FindsTheWayRoundALongWall) {
  OccupancyGrid g = test::FreeMap(250);
  test::FillBox(g, 3.0, 0.0, 3.2, 5.3);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Planner planner(PlannerSettings{}, TriangleShape{}, seed);
    planner.SetStart({1.0, 1.0, 0.0});
    planner.SetGoal({5.3, 1.0});
    planner.RunCycles(g, 5000);
    ASSERT_TRUE(planner.BestFeasible()) << "seed " << seed;
    EXPECT_FALSE(PathHitsGrid(g, planner.Best(), 0.0));
    // Over the wall's end at 5.3 m and back: about 2 * hypot(2.1, 4.6) = 10.1 m.
    EXPECT_LT(planner.Best().length_m, 10.8) << "seed " << seed;
  }
}

}  // namespace
}  // namespace pe::planner

namespace pe::planner {
namespace {

// Two ways round a box, equally long: the robot must not be sent back and forth between them
// while the planner refines both (seen: a pursuer dithering 2 s between two ways round until the
// stuck detector fired). Counts how often the best path's side changes.
int SideFlips(const PlannerSettings& s, std::uint64_t seed) {
  OccupancyGrid g = test::FreeMap(200);
  test::FillBox(g, 2.2, 1.8, 2.8, 3.2);
  Planner planner(s, TriangleShape{}, seed);
  planner.SetGoal({4.5, 2.5});
  int flips = 0, side = 0;
  Pose2 robot{0.5, 2.5, 0.0};
  for (int tick = 0; tick < 30; ++tick) {
    planner.SetStart(robot);
    planner.RunCycles(g, 25);
    if (!planner.BestFeasible()) continue;
    const Path& best = planner.Best();
    // The robot takes 3 cm along the best path's first segment (a slow robot: the planner sees
    // many ticks before the way round is decided by where the robot is).
    const Vec2 d = best.knots[1] - best.knots[0];
    if (d.norm() > 0.03) {
      robot = {robot.x + 0.03 * d.x() / d.norm(), robot.y + 0.03 * d.y() / d.norm(),
               std::atan2(d.y(), d.x())};
    }
    double y = 0.0;  // the side: where the path passes the box's middle
    for (int i = 0; i + 1 < best.size; ++i) {
      const Vec2 a = best.knots[i], b = best.knots[i + 1];
      if ((a.x() - 2.5) * (b.x() - 2.5) <= 0.0 && a.x() != b.x()) {
        y = a.y() + (b.y() - a.y()) * (2.5 - a.x()) / (b.x() - a.x());
      }
    }
    const int now = y > 2.5 ? 1 : -1;
    flips += side != 0 && now != side;
    side = now;
  }
  return flips;
}

TEST(Planner, KeepsToOneWayRoundWhileTheOtherIsRefined) {
  PlannerSettings s;
  s.clearance_margin_m = 0.05;
  const auto flips = [&](const PlannerSettings& settings) {
    int total = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) total += SideFlips(settings, seed);
    return total;
  };
  const int kept = flips(s);
  EXPECT_LE(kept, 3) << "over 20 planner seeds (the old 5 cm margin: 4)";
  s.switch_margin_m = 0.0;
  EXPECT_GT(flips(s), kept) << "without the hysteresis the robot is sent back and forth more";
}

}  // namespace
}  // namespace pe::planner
