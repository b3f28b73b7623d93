// pe_bench_chase's start sampler and goal placement on the shipped maps, and its cell names.
#include <gtest/gtest.h>

#include <set>

#include "common/map_io.hpp"
#include "tests/support/process.hpp"
#include "tools/pe_bench_chase/cells.hpp"
#include "tools/pe_bench_chase/starts.hpp"

namespace pe::bench_chase {
namespace {

constexpr double kIn = kMetresPerInch;

class StartsTest : public ::testing::TestWithParam<const char*> {
 protected:
  MapData map_ = LoadMap(test::SourcePath(std::string("maps/") + GetParam() + ".yaml"));
  StartSampler sampler_{map_.grid};
};

TEST_P(StartsTest, FreeInSightAtTheDistanceFacingEachOther) {
  for (const double d_in : {100.0, 150.0, 200.0}) {
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const std::optional<ChaseStart> s = sampler_.Sample(seed, d_in * kIn);
      ASSERT_TRUE(s.has_value()) << seed << " " << d_in;
      EXPECT_NEAR((s->pursuer.position() - s->evader.position()).norm(), d_in * kIn, 1e-9);
      EXPECT_TRUE(sampler_.Free(s->pursuer));
      EXPECT_TRUE(sampler_.Free(s->evader));
      EXPECT_FALSE(
          TriangleHitsOccupied(map_.grid, TriangleVertices(s->pursuer, StartRules{}.robot)));
      EXPECT_FALSE(
          TriangleHitsOccupied(map_.grid, TriangleVertices(s->evader, StartRules{}.robot)));
      EXPECT_TRUE(sampler_.InSight(s->pursuer.position(), s->evader.position()));
      // Each heading points at the other robot.
      const Vec2 pe = s->evader.position() - s->pursuer.position();
      EXPECT_NEAR(WrapAngle(s->pursuer.theta - std::atan2(pe.y(), pe.x())), 0.0, 1e-9);
      EXPECT_NEAR(WrapAngle(s->evader.theta - std::atan2(-pe.y(), -pe.x())), 0.0, 1e-9);
    }
  }
}

TEST_P(StartsTest, GoalOnTheFarSideFarEnoughAndReachable) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const ChaseStart s = *sampler_.Sample(seed, 150 * kIn);
    const Vec2 away = s.evader.position() - s.pursuer.position();
    const Vec2 to_goal = s.goal - s.evader.position();
    EXPECT_GE(to_goal.norm(), 300 * kIn);
    EXPECT_GT(away.dot(to_goal), 0.0);  // beyond the evader, seen from the pursuer
    EXPECT_GE(away.normalized().dot(to_goal.normalized()), 0.5 - 1e-9);
    const std::vector<std::uint8_t> reach = sampler_.Reachable(s.evader.position());
    const CellIndex g = map_.grid.WorldToCell(s.goal);
    EXPECT_TRUE(reach[map_.grid.Index(g.x, g.y)]);
    EXPECT_TRUE(sampler_.GoalOk(s, reach));
  }
}

TEST_P(StartsTest, DeterministicPerSeedAndDifferentAcrossSeeds) {
  std::set<double> xs;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const ChaseStart a = *sampler_.Sample(seed, 100 * kIn);
    const StartSampler other(map_.grid);
    const ChaseStart b = *other.Sample(seed, 100 * kIn);
    EXPECT_EQ(a.pursuer.x, b.pursuer.x);
    EXPECT_EQ(a.evader.y, b.evader.y);
    EXPECT_EQ(a.goal, b.goal);
    xs.insert(a.evader.x);
  }
  EXPECT_EQ(xs.size(), 5u);
}

INSTANTIATE_TEST_SUITE_P(Maps, StartsTest, ::testing::Values("arena", "open"));

TEST(Starts, ABlockedLineIsNotInSightAndAWallIsNotFree) {
  OccupancyGrid g(200, 200, kIn, Vec2::Zero(), Cell::kFree);
  for (int y = 0; y < 200; ++y) g.Set(100, y, Cell::kOccupied);
  const StartSampler s(g);
  EXPECT_FALSE(s.InSight(Vec2(50 * kIn, 50 * kIn), Vec2(150 * kIn, 50 * kIn)));
  EXPECT_TRUE(s.InSight(Vec2(50 * kIn, 50 * kIn), Vec2(50 * kIn, 150 * kIn)));
  EXPECT_FALSE(s.Free({100.5 * kIn, 50 * kIn, 0.0}));
  EXPECT_FALSE(s.Free({110 * kIn, 50 * kIn, 0.0}));  // too close to turn round
  EXPECT_TRUE(s.Free({150 * kIn, 100 * kIn, 0.0}));
}

TEST(Cells, NamesParseBackAndTheRequiredSetIsEleven) {
  const std::vector<CellSpec> req = RequiredCells();
  ASSERT_EQ(req.size(), 11u);
  EXPECT_EQ(req[0].Name(), "open_survive_p20_intelligent_ours_d150");
  for (const CellSpec& c : req) {
    const std::optional<CellSpec> back = ParseCell(c.Name());
    ASSERT_TRUE(back.has_value()) << c.Name();
    EXPECT_EQ(back->Name(), c.Name());
  }
  for (const std::string& n : AllCellNames()) EXPECT_TRUE(ParseCell(n).has_value()) << n;
  EXPECT_FALSE(ParseCell("arena_goal_p20_intelligent_smart_dall").has_value());
  // Ours against each other pursuer per intent (6), intelligent against direct (1).
  EXPECT_EQ(Comparisons(req).size(), 7u);
  const std::optional<CellSpec> pooled = ParseCell("arena_goal_p20_intelligent_naive_dall");
  EXPECT_EQ(pooled->DistanceIn(1), 100.0);
  EXPECT_EQ(pooled->DistanceIn(2), 150.0);
  EXPECT_EQ(pooled->DistanceIn(3), 200.0);
  EXPECT_EQ(pooled->DistanceIn(4), 100.0);
  EXPECT_EQ(pooled->pursuer_speed_in_s(), 36.0);
}

}  // namespace
}  // namespace pe::bench_chase
