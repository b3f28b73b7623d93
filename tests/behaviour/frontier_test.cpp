// The frontier-exploration baseline (Yamauchi 1997): frontier cells, regions, the nearest
// accessible frontier by path length, and the behaviour's re-choosing.
#include <gtest/gtest.h>

#include "agent/behaviour/frontier.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;

Vec2 In(double x, double y) { return {x * kIn, y * kIn}; }

void FillRect(OccupancyGrid& g, int x0, int y0, int x1, int y1, Cell c) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (g.InBounds(x, y)) g.Set(x, y, c);
    }
  }
}

TEST(FrontierTest, FrontierCellsAreKnownFreeNextToUnknown) {
  OccupancyGrid g(20, 10, kIn, Vec2::Zero(), Cell::kUnknown);
  FillRect(g, 0, 0, 9, 9, Cell::kFree);
  g.Set(9, 5, Cell::kOccupied);  // an obstacle on the edge is no frontier
  const std::vector<std::uint8_t> f = FrontierCells(g);
  int count = 0;
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) {
      const bool expected = x == 9 && y != 5;
      EXPECT_EQ(f[static_cast<std::size_t>(y) * 20 + x] != 0, expected) << x << "," << y;
      count += f[static_cast<std::size_t>(y) * 20 + x];
    }
  }
  EXPECT_EQ(count, 9);
  std::vector<int> labels;
  const std::vector<int> sizes = LabelFrontierRegions(g, f, labels);
  ASSERT_EQ(sizes.size(), 3u);  // split by the obstacle: rows 0-4 and rows 6-9
  EXPECT_EQ(sizes[1], 5);
  EXPECT_EQ(sizes[2], 4);
}

// A known room 200 x 100 in with a wall across its middle (a gap at the top); unknown beyond
// the left and right edges through doors.
struct TwoDoors {
  TwoDoors() : g(300, 100, kIn, Vec2::Zero(), Cell::kUnknown) {
    FillRect(g, 50, 0, 249, 99, Cell::kFree);
    FillRect(g, 50, 0, 50, 99, Cell::kOccupied);
    FillRect(g, 249, 0, 249, 99, Cell::kOccupied);
    FillRect(g, 50, 10, 50, 40, Cell::kFree);    // left door (to unknown)
    FillRect(g, 249, 10, 249, 40, Cell::kFree);  // right door
    FillRect(g, 0, 0, 299, 0, Cell::kOccupied);
    FillRect(g, 0, 99, 299, 99, Cell::kOccupied);
  }
  OccupancyGrid g;
};

TEST(FrontierTest, NearestFrontierIsTheNearestByPathNotByStraightLine) {
  TwoDoors m;
  // A wall from the bottom up to y = 80 at x = 120: the left door is nearer in a straight line
  // from (140, 25) but the way there goes round the top of the wall.
  FillRect(m.g, 120, 0, 121, 80, Cell::kOccupied);
  const VisibilityField field(m.g);
  const SeedSettings s;
  const ReachableSet reach(field, In(140, 25), s.passage_clearance_m, s.start_radius_m);
  const SeedCandidates cands(field, reach, s.seed_clearance_m);
  const std::optional<Vec2> target = NearestFrontier(m.g, cands, reach, In(140, 25), 8);
  ASSERT_TRUE(target.has_value());
  EXPECT_NEAR(target->x(), 249.5 * kIn, 1e-9) << target->transpose() / kIn;
  // Without the wall the left door wins.
  TwoDoors open;
  const VisibilityField field2(open.g);
  const ReachableSet reach2(field2, In(140, 25), s.passage_clearance_m, s.start_radius_m);
  const SeedCandidates cands2(field2, reach2, s.seed_clearance_m);
  const std::optional<Vec2> target2 = NearestFrontier(open.g, cands2, reach2, In(120, 25), 8);
  ASSERT_TRUE(target2.has_value());
  EXPECT_NEAR(target2->x(), 50.5 * kIn, 1e-9) << target2->transpose() / kIn;
}

TEST(FrontierTest, SmallRegionsAreIgnoredAndNoFrontierGivesNothing) {
  OccupancyGrid g(100, 100, kIn, Vec2::Zero(), Cell::kFree);
  FillRect(g, 0, 0, 99, 0, Cell::kOccupied);
  FillRect(g, 0, 99, 99, 99, Cell::kOccupied);
  FillRect(g, 0, 0, 0, 99, Cell::kOccupied);
  FillRect(g, 99, 0, 99, 99, Cell::kOccupied);
  g.Set(70, 70, Cell::kUnknown);  // one unseen cell: a 4-cell frontier region
  const VisibilityField field(g);
  const SeedSettings s;
  const ReachableSet reach(field, In(30, 30), s.passage_clearance_m, s.start_radius_m);
  const SeedCandidates cands(field, reach, s.seed_clearance_m);
  EXPECT_FALSE(NearestFrontier(g, cands, reach, In(30, 30), 8).has_value());
  EXPECT_TRUE(NearestFrontier(g, cands, reach, In(30, 30), 4).has_value());
}

TEST(FrontierTest, BehaviourGoesToTheFrontierAndMovesOnWhenItIsExplored) {
  TwoDoors m;
  FrontierBehaviour b;
  const Pose2 pose{In(100, 25).x(), In(100, 25).y(), 0.0};
  BehaviourOutput out = b.Step({0.0, pose, m.g, std::nullopt, false, false, false});
  EXPECT_EQ(out.mode_name, "frontier");
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_NEAR(out.goal->x(), 50.5 * kIn, 1e-9);
  // The left side gets explored (and closed): the target moves to the right door.
  FillRect(m.g, 0, 0, 49, 99, Cell::kFree);
  FillRect(m.g, 0, 0, 0, 99, Cell::kOccupied);
  out = b.Step({0.05, pose, m.g, std::nullopt, false, false, false});
  EXPECT_NEAR(out.goal->x(), 50.5 * kIn, 1e-9);  // rate-limited: not yet
  out = b.Step({0.5, pose, m.g, std::nullopt, false, false, false});
  ASSERT_TRUE(out.goal.has_value());
  EXPECT_NEAR(out.goal->x(), 249.5 * kIn, 1e-9);
  EXPECT_EQ(b.choices(), 2);
  // Stuck: a bounded random walk, then frontier again.
  out = b.Step({0.6, pose, m.g, std::nullopt, true, false, false});
  EXPECT_EQ(out.mode_name, "random_walk");
  EXPECT_TRUE(out.random_walk);
  out = b.Step({4.0, pose, m.g, std::nullopt, false, false, false});
  EXPECT_EQ(out.mode_name, "frontier");
  EXPECT_GT(b.ModeSeconds()[1], 3.0 - 1e-9);
}

}  // namespace
}  // namespace pe::behaviour
