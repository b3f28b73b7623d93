// Visibility (Algorithm 3) on hand-made belief maps: the fast field agrees with the exact ray
// cast, max visibility prefers open and unknown space, min visibility finds a hidden pocket, and
// seeds keep clear of obstacles and within their disc.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "agent/behaviour/modes.hpp"
#include "agent/behaviour/smart_seeding.hpp"
#include "agent/behaviour/visibility.hpp"
#include "tests/behaviour/test_rooms.hpp"

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;

// A grid at 1 inch per cell, all `fill`, with a one-cell occupied border.
OccupancyGrid Box(int w, int h, Cell fill = Cell::kFree) {
  return test_rooms::WalledRoom(w, h, fill);
}

void FillRect(OccupancyGrid& g, int x0, int y0, int x1, int y1, Cell c) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (g.InBounds(x, y)) g.Set(x, y, c);
    }
  }
}

Vec2 In(double x_in, double y_in) { return {x_in * kIn, y_in * kIn}; }

bool InRect(const Vec2& p, double x0_in, double y0_in, double x1_in, double y1_in) {
  return p.x() >= x0_in * kIn && p.x() <= x1_in * kIn && p.y() >= y0_in * kIn &&
         p.y() <= y1_in * kIn;
}

// A seeded field of random boxes, thin walls and one-pixel diagonal lines, partly unknown.
OccupancyGrid RandomField(int size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  OccupancyGrid g(size, size, kIn, Vec2::Zero(), Cell::kFree);
  std::uniform_int_distribution<int> pos(0, size - 1);
  std::uniform_int_distribution<int> len(3, 40);
  for (int i = 0; i < 40; ++i) {
    const int x = pos(rng), y = pos(rng);
    FillRect(g, x, y, x + len(rng), y + len(rng) / 4, Cell::kOccupied);
  }
  for (int i = 0; i < 20; ++i) {  // diagonal one-pixel lines
    const int x = pos(rng), y = pos(rng), l = len(rng) * 2;
    for (int k = 0; k < l; ++k) {
      if (g.InBounds(x + k, y + k)) g.Set(x + k, y + k, Cell::kOccupied);
    }
  }
  for (int i = 0; i < 10; ++i) {
    const int x = pos(rng), y = pos(rng);
    for (int yy = y; yy < y + 50; ++yy) {
      for (int xx = x; xx < x + 50; ++xx) {
        if (g.InBounds(xx, yy) && g.At(xx, yy) == Cell::kFree) g.Set(xx, yy, Cell::kUnknown);
      }
    }
  }
  return g;
}

TEST(VisibilityTest, FieldRaysMatchTheExactRayCast) {
  const OccupancyGrid g = RandomField(300, 11);
  const VisibilityField field(g);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> coord(-0.2, 300 * kIn + 0.2);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  int rays = 0;
  int off = 0;
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 o(coord(rng), coord(rng));
    const double a = angle(rng);
    const Vec2 dir(std::cos(a), std::sin(a));
    const double exact = pe::CastRay(g, o, dir, 240 * kIn);
    const double fast = field.CastRay(o, dir, 240 * kIn);
    ++rays;
    const double diff = std::abs(exact - fast);
    worst = std::max(worst, diff);
    if (diff > 1e-9) ++off;
  }
  // Exact to rounding; a ray through a cell corner may be decided the other way, by one cell.
  EXPECT_LE(off, rays / 1000) << "rays off by more than 1e-9 m";
  EXPECT_LE(worst, 1.5 * kIn);
}

TEST(VisibilityTest, RaysFromCellCornersAndAlongGridLinesMatchTheExactRayCast) {
  // Origins on cell corners and edges, directions along and near the axes: where a marcher that
  // floors positions can get stuck on a boundary.
  const OccupancyGrid g = RandomField(200, 3);
  const VisibilityField field(g);
  std::vector<Vec2> dirs = RayDirections(180);
  for (const Vec2& d : {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)}) dirs.push_back(d);
  std::vector<double> fast(dirs.size());
  int off = 0;
  int rays = 0;
  for (const Vec2& o : {In(100, 100), In(20, 30), In(150.5, 60), In(42, 77.5), In(1, 1),
                        In(120, 20), In(60, 160), In(170, 130)}) {
    // A boundary point touching an obstacle is inside it or not depending on the direction;
    // only free corners compare.
    const CellIndex c = g.WorldToCell(o);
    if (g.IsOccupied(c.x, c.y) || g.IsOccupied(c.x - 1, c.y) || g.IsOccupied(c.x, c.y - 1) ||
        g.IsOccupied(c.x - 1, c.y - 1)) {
      continue;
    }
    field.CastRays(o, dirs, 240 * kIn, fast);
    for (std::size_t i = 0; i < dirs.size(); ++i, ++rays) {
      const double exact = pe::CastRay(g, o, dirs[i], 240 * kIn);
      EXPECT_NEAR(fast[i], exact, 1.5 * kIn) << o.transpose() / kIn << " dir " << i;
      if (std::abs(fast[i] - exact) > 1e-6) ++off;
    }
  }
  EXPECT_GE(rays, 3 * static_cast<int>(dirs.size()));
  EXPECT_LE(off, rays / 50);
}

TEST(VisibilityTest, ScoreMatchesTheReferenceDefinition) {
  const OccupancyGrid g = RandomField(200, 5);
  const VisibilityField field(g);
  for (const Vec2& p : {In(20, 30), In(100, 100), In(150, 60)}) {
    EXPECT_NEAR(field.Score(p, 180, 240 * kIn), VisibilityScore(g, p, 180, 240 * kIn), 2 * kIn);
  }
}

TEST(VisibilityTest, UnknownCellsAreTransparent) {
  OccupancyGrid g = Box(300, 50, Cell::kUnknown);
  const VisibilityField field(g);
  EXPECT_NEAR(field.CastRay(In(10, 25), Vec2(1, 0), 240 * kIn), 240 * kIn, 1e-12);
  g.Set(100, 25, Cell::kOccupied);
  const VisibilityField field2(g);
  EXPECT_NEAR(field2.CastRay(In(10.5, 25.5), Vec2(1, 0), 240 * kIn), 89.5 * kIn, 1e-9);
}

TEST(VisibilityTest, MaxVisibilityPicksTheOpenRoomOverTheCorridor) {
  // Left: a 150 x 150 in room; right: a 30 in wide, 250 in long corridor from its middle.
  OccupancyGrid g = Box(400, 150);
  FillRect(g, 150, 0, 399, 59, Cell::kOccupied);
  FillRect(g, 150, 90, 399, 149, Cell::kOccupied);
  const VisibilityField field(g);
  const ReachableSet reach(field, In(75, 75), 6 * kIn, 12 * kIn);
  const SeedSettings settings;
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    std::mt19937_64 rng(seed);
    const auto best = MaxVisibility(field, cands, settings, rng);
    ASSERT_TRUE(best.has_value());
    EXPECT_TRUE(InRect(best->point, 0, 0, 150, 150))
        << "seed " << seed << " chose " << best->point.transpose() / kIn;
  }
}

TEST(VisibilityTest, MaxVisibilityPicksUnknownOverKnownClosedSpace) {
  // Left: a known room of 120 x 120 in, closed but for a 30 in door; right: unknown space.
  OccupancyGrid g = Box(500, 200, Cell::kUnknown);
  FillRect(g, 1, 1, 119, 198, Cell::kFree);
  FillRect(g, 120, 0, 121, 199, Cell::kOccupied);
  FillRect(g, 120, 85, 121, 115, Cell::kFree);  // door
  const VisibilityField field(g);
  const ReachableSet reach(field, In(60, 100), 6 * kIn, 12 * kIn);
  const SeedSettings settings;
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    std::mt19937_64 rng(seed);
    const auto best = MaxVisibility(field, cands, settings, rng);
    ASSERT_TRUE(best.has_value());
    EXPECT_GT(best->point.x(), 122 * kIn) << "seed " << seed;
  }
}

TEST(VisibilityTest, MinVisibilityLiesInAHiddenPocket) {
  // An open room with an L-shaped dead end: in from the room's right wall by a 16 in passage,
  // then up into a 40 x 40 in pocket that no ray from the room reaches.
  OccupancyGrid g = Box(300, 200);
  FillRect(g, 200, 0, 299, 199, Cell::kOccupied);
  FillRect(g, 200, 40, 259, 55, Cell::kFree);  // passage
  FillRect(g, 244, 56, 283, 95, Cell::kFree);  // pocket
  FillRect(g, 244, 40, 283, 55, Cell::kFree);  // corner
  const VisibilityField field(g);
  const ReachableSet reach(field, In(100, 100), 6 * kIn, 12 * kIn);
  SeedSettings settings;
  settings.num_seeds = 3000;
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  ASSERT_TRUE(cands.Contains(In(264, 80)));
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    std::mt19937_64 rng(seed);
    const auto least = MinVisibility(field, cands, settings, rng);
    ASSERT_TRUE(least.has_value());
    EXPECT_TRUE(InRect(least->point, 244, 56, 284, 96))
        << "seed " << seed << " chose " << least->point.transpose() / kIn;
  }
}

TEST(VisibilityTest, SeedsNeverFallInObstaclesAndTheRobotFitsThere) {
  const OccupancyGrid g = RandomField(300, 21);
  const VisibilityField field(g);
  const SeedSettings settings;
  const ReachableSet reach(field, In(150, 150), settings.passage_clearance_m,
                           settings.start_radius_m);
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  ASSERT_FALSE(cands.empty());
  std::mt19937_64 rng(4);
  const TriangleShape shape;
  for (const Vec2& s : cands.Uniform(2000, rng)) {
    const CellIndex c = g.WorldToCell(s);
    ASSERT_FALSE(g.IsOccupied(c.x, c.y));
    for (int k = 0; k < 8; ++k) {
      const Pose2 pose{s.x(), s.y(), k * kPi / 4};
      EXPECT_FALSE(TriangleHitsOccupied(g, TriangleVertices(pose, shape)))
          << s.transpose() / kIn << " heading " << k * 45;
    }
  }
}

TEST(VisibilityTest, NarrowGapsAreTrapsWideOnesAreNot) {
  // Two rooms joined by a gap in a wall; the right room is reachable only if the robot fits.
  for (const int gap_in : {10, 14}) {
    OccupancyGrid g = Box(200, 100);
    FillRect(g, 100, 0, 101, 99, Cell::kOccupied);
    FillRect(g, 100, 50, 101, 50 + gap_in - 1, Cell::kFree);
    const VisibilityField field(g);
    const ReachableSet reach(field, In(50, 50), 6 * kIn, 12 * kIn);
    EXPECT_EQ(reach.Reachable(150, 50), gap_in >= 12) << "gap " << gap_in << " in";
    EXPECT_TRUE(reach.Reachable(50, 50));
  }
}

TEST(VisibilityTest, ReachabilityStartsNextToAWall) {
  OccupancyGrid g = Box(100, 100);
  const VisibilityField field(g);
  // The robot's centroid 4 in from the wall: its own cell is below the passage clearance.
  const ReachableSet reach(field, In(4.5, 50), 6 * kIn, 12 * kIn);
  EXPECT_TRUE(reach.Reachable(50, 50));
}

TEST(VisibilityTest, SmartSeedsStayWithinTheirRadius) {
  const OccupancyGrid g = RandomField(300, 8);
  const VisibilityField field(g);
  const SeedSettings settings;
  const ReachableSet reach(field, In(150, 150), settings.passage_clearance_m,
                           settings.start_radius_m);
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  const SmartSeedingSettings smart;
  std::mt19937_64 rng(9);
  const Vec2 last = In(150, 150);
  const auto seeds = cands.InDisc(last, smart.radius_m, smart.num_seeds, rng);
  ASSERT_FALSE(seeds.empty());
  for (const Vec2& s : seeds) {
    EXPECT_LE((s - last).norm(), smart.radius_m);
    EXPECT_TRUE(cands.Contains(s));
  }
  const auto choice = SmartSeeding(field, cands, last, {}, settings, smart, rng);
  ASSERT_TRUE(choice.has_value());
  EXPECT_LE((choice->point - last).norm(), smart.radius_m);
}

TEST(VisibilityTest, SmartSeedingPicksTheSeedThatSeesAroundTheCorner) {
  // The evader was last seen at the mouth of a corridor going up from a room; the seed that looks
  // down the corridor sees the watch points there, one off to the side does not.
  OccupancyGrid g = Box(300, 300);
  FillRect(g, 0, 150, 299, 299, Cell::kOccupied);
  FillRect(g, 130, 150, 169, 298, Cell::kFree);  // corridor up, 40 in wide
  const VisibilityField field(g);
  const SeedSettings settings;
  const ReachableSet reach(field, In(50, 50), settings.passage_clearance_m,
                           settings.start_radius_m);
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  const Vec2 last = In(150, 160);
  const std::vector<Vec2> predicted = {In(150, 190), In(150, 220)};
  const WatchPoints w = MakeWatchPoints(field, last, predicted, SmartSeedingSettings{});
  const double below = SmartSeedingScore(field, In(150, 110), w.points, w.weights, settings);
  const double aside = SmartSeedingScore(field, In(95, 120), w.points, w.weights, settings);
  EXPECT_GT(below, aside);
  std::mt19937_64 rng(1);
  const auto choice =
      SmartSeeding(field, cands, last, predicted, settings, SmartSeedingSettings{}, rng);
  ASSERT_TRUE(choice.has_value());
  EXPECT_TRUE(field.LineOfSight(choice->point, predicted[1]));
}

// Adds a few obstacle pieces as mapping does between two re-chooses: wall stretches, isolated
// cells, a diagonal line.
void AddObstacles(OccupancyGrid& g, std::mt19937_64& rng, int pieces) {
  std::uniform_int_distribution<int> pos(0, g.width() - 1);
  std::uniform_int_distribution<int> len(1, 12);
  for (int i = 0; i < pieces; ++i) {
    const int x = pos(rng), y = pos(rng), l = len(rng);
    for (int k = 0; k < l; ++k) {
      const int xx = i % 3 == 0 ? x + k : x + (i % 3 == 2 ? k : 0);
      const int yy = i % 3 == 1 ? y + k : y + (i % 3 == 2 ? k : 0);
      if (g.InBounds(xx, yy)) g.Set(xx, yy, Cell::kOccupied);
    }
  }
}

TEST(VisibilityTest, IncrementalUpdateAgreesWithARebuild) {
  OccupancyGrid g = RandomField(300, 31);
  VisibilityField field(g);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(0.0, 300 * kIn);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int round = 0; round < 6; ++round) {
    AddObstacles(g, rng, 20);
    EXPECT_TRUE(field.Update(g));
    const VisibilityField rebuilt(g);
    EXPECT_EQ(field.fingerprint(), rebuilt.fingerprint());
    EXPECT_EQ(field.fingerprint(), OccupancyFingerprint(g));
    double worst = 0.0;
    for (int iy = 0; iy < g.height(); ++iy) {
      for (int ix = 0; ix < g.width(); ++ix) {
        ASSERT_EQ(field.Blocked(ix, iy), rebuilt.Blocked(ix, iy)) << ix << "," << iy;
        worst = std::max(worst, std::abs(field.ClearanceM(ix, iy) - rebuilt.ClearanceM(ix, iy)));
      }
    }
    // The brushfire spreads nearest obstacles over 8 neighbours: exact but in rare corners.
    EXPECT_LE(worst, 0.01 * kIn) << "round " << round;
    int off = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vec2 o(coord(rng), coord(rng));
      const double a = angle(rng);
      const Vec2 dir(std::cos(a), std::sin(a));
      const double exact = pe::CastRay(g, o, dir, 240 * kIn);
      if (std::abs(field.CastRay(o, dir, 240 * kIn) - exact) > 1e-9) ++off;
    }
    EXPECT_LE(off, 4) << "round " << round;
  }
  EXPECT_FALSE(field.Update(g));  // nothing new
}

TEST(VisibilityTest, ANewWallInOpenSpaceGivesTheSameFieldAsARebuild) {
  // Large changed regions: the update gives up on the local fill and rebuilds.
  OccupancyGrid g = Box(300, 300, Cell::kUnknown);
  VisibilityField field(g);
  FillRect(g, 20, 150, 280, 150, Cell::kOccupied);
  FillRect(g, 150, 20, 150, 280, Cell::kOccupied);
  EXPECT_TRUE(field.Update(g));
  const VisibilityField rebuilt(g);
  EXPECT_EQ(field.fingerprint(), rebuilt.fingerprint());
  for (int iy = 0; iy < g.height(); ++iy) {
    for (int ix = 0; ix < g.width(); ++ix) {
      ASSERT_NEAR(field.ClearanceM(ix, iy), rebuilt.ClearanceM(ix, iy), 1e-6) << ix << "," << iy;
    }
  }
}

TEST(VisibilityTest, ClearedCellsAndOtherGeometryRebuild) {
  OccupancyGrid g = Box(100, 100);
  FillRect(g, 40, 40, 60, 60, Cell::kOccupied);
  VisibilityField field(g);
  FillRect(g, 40, 40, 60, 60, Cell::kFree);  // a mapping correction: cells cleared
  EXPECT_TRUE(field.Update(g));
  EXPECT_NEAR(field.CastRay(In(20.5, 50.5), Vec2(1, 0), 240 * kIn), 78.5 * kIn, 1e-9);
  const OccupancyGrid bigger = Box(120, 100);
  EXPECT_TRUE(field.Update(bigger));
  EXPECT_EQ(field.width(), 120);
  EXPECT_EQ(field.fingerprint(), OccupancyFingerprint(bigger));
}

TEST(VisibilityTest, BoundedScoreGivesUpOnlyOnSeedsThatCannotWin) {
  const OccupancyGrid g = RandomField(300, 13);
  const VisibilityField field(g);
  const RayTable table(RayDirections(180));
  const double range = 240 * kIn;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coord(0.0, 300 * kIn);
  int gave_up = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec2 p(coord(rng), coord(rng));
    const double score = field.Score(p, table, range);
    const double threshold = std::uniform_real_distribution<double>(0.0, 180 * range)(rng);
    const std::optional<double> above = field.BoundedScore(p, table, range, {threshold, 1e300});
    if (above) {
      EXPECT_EQ(*above, score);  // bit for bit
    } else {
      EXPECT_LE(score, threshold);
      ++gave_up;
    }
    const std::optional<double> below = field.BoundedScore(p, table, range, {-1.0, threshold});
    if (below) {
      EXPECT_EQ(*below, score);
    } else {
      EXPECT_GE(score, threshold);
    }
  }
  EXPECT_GT(gave_up, 0);
}

TEST(VisibilityTest, MaxVisibilityChoosesTheBestScoredSeed) {
  // Pruned scoring must choose what scoring every seed in full would.
  const OccupancyGrid g = RandomField(300, 17);
  const VisibilityField field(g);
  const SeedSettings settings;
  const ReachableSet reach(field, In(150, 150), settings.passage_clearance_m,
                           settings.start_radius_m);
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    std::mt19937_64 rng(seed);
    std::mt19937_64 same(seed);
    const auto best = MaxVisibility(field, cands, settings, rng);
    ASSERT_TRUE(best.has_value());
    double top = -1.0;
    Vec2 top_point = Vec2::Zero();
    for (const Vec2& p : cands.Uniform(settings.num_seeds, same)) {
      const double s = field.Score(p, settings.rays, settings.max_range_m);
      if (s > top) {
        top = s;
        top_point = p;
      }
    }
    EXPECT_EQ(best->score, top);
    EXPECT_EQ(best->point, top_point);
    // With a per-seed bonus (as the pursuer's unknown-area term): the same as in full.
    const auto bonus = [](const Vec2& p) { return 40.0 * p.x(); };
    std::mt19937_64 rng2(seed);
    std::mt19937_64 same2(seed);
    const auto with_bonus = MaxVisibility(field, cands, settings, rng2, bonus);
    ASSERT_TRUE(with_bonus.has_value());
    double top2 = -1.0;
    Vec2 top2_point = Vec2::Zero();
    for (const Vec2& p : cands.Uniform(settings.num_seeds, same2)) {
      const double s = field.Score(p, settings.rays, settings.max_range_m) + bonus(p);
      if (s > top2) {
        top2 = s;
        top2_point = p;
      }
    }
    EXPECT_EQ(with_bonus->score, top2);
    EXPECT_EQ(with_bonus->point, top2_point);
    EXPECT_NE(with_bonus->point, best->point);  // the bonus matters on this map
  }
}

TEST(VisibilityTest, NoCandidatesGivesNoChoice) {
  const OccupancyGrid g = Box(20, 20);  // too small for the robot
  const VisibilityField field(g);
  const SeedSettings settings;
  const ReachableSet reach(field, In(10, 10), settings.passage_clearance_m,
                           settings.start_radius_m);
  const SeedCandidates cands(field, reach, settings.seed_clearance_m);
  std::mt19937_64 rng(1);
  EXPECT_FALSE(MaxVisibility(field, cands, settings, rng).has_value());
  EXPECT_FALSE(MinVisibility(field, cands, settings, rng).has_value());
}

TEST(VisibilityTest, CandidatesBroughtUpToDateInPlaceEqualAFreshFill) {
  // Walls appear a few cells at a time, as the mapping task sees them; some close doors. Whether
  // the cache shrinks its sets in place or fills afresh, they must equal a fresh fill's.
  OccupancyGrid g = Box(240, 160);
  FillRect(g, 120, 1, 121, 60, Cell::kOccupied);  // two rooms joined by a door at y 61..99
  FillRect(g, 120, 100, 121, 158, Cell::kOccupied);
  const Vec2 robot = In(40, 80);
  const SeedSettings s;
  FieldCache fields(FieldCache::NearClearanceFor(s));
  CandidateCache cache;
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> x(2, 237), y(2, 157), len(1, 25), coin(0, 1);
  for (int round = 0; round < 80; ++round) {
    if (round == 60) FillRect(g, 120, 61, 121, 99, Cell::kOccupied);  // the door closes
    const int x0 = x(rng), y0 = y(rng), n = len(rng);
    const bool horizontal = coin(rng) == 1;
    for (int k = 0; k < n; ++k) {
      const int cx = horizontal ? x0 + k : x0, cy = horizontal ? y0 : y0 + k;
      if (std::hypot(cx - 40, cy - 80) > 20) FillRect(g, cx, cy, cx, cy, Cell::kOccupied);
    }
    fields.Update(g);
    const SeedCandidates& kept = cache.Update(fields.field(), robot, s);
    const ReachableSet fresh_reach(fields.field(), robot, s.passage_clearance_m, s.start_radius_m);
    const SeedCandidates fresh(fields.field(), fresh_reach, s.seed_clearance_m);
    ASSERT_EQ(cache.reach().count(), fresh_reach.count()) << "round " << round;
    ASSERT_EQ(cache.reach().cells(), fresh_reach.cells()) << "round " << round;
    ASSERT_EQ(kept.size(), fresh.size()) << "round " << round;
    for (int iy = 0; iy < g.height(); ++iy) {
      for (int ix = 0; ix < g.width(); ++ix) {
        const Vec2 p = g.CellCenter(ix, iy);
        ASSERT_EQ(kept.Contains(p), fresh.Contains(p))
            << "round " << round << " " << ix << "," << iy;
      }
    }
  }
  // Both ways were taken: in place for most walls, afresh for the door and for big changes.
  EXPECT_GT(cache.shrunk(), 20);
  EXPECT_GT(cache.recomputed(), 1);
  EXPECT_FALSE(cache.reach().Reachable(200, 80));  // the right room is cut off
}

TEST(VisibilityTest, NearFieldAnswersClearanceAndRaysAsTheFullFieldDoes) {
  // The near field keeps distances only as far as its clearance needs; its clearance tests must
  // equal the full field's, its rays the exact cast's, built afresh and kept up to date alike.
  OccupancyGrid g = Box(200, 140);
  FillRect(g, 60, 30, 90, 50, Cell::kOccupied);
  FillRect(g, 130, 80, 135, 139, Cell::kOccupied);
  const double clearance_m = 12 * kIn;
  FieldCache cache(clearance_m);
  cache.Update(g);
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<int> x(1, 198), y(1, 138);
  const std::vector<Vec2> dirs = RayDirections(90);
  for (int round = 0; round < 6; ++round) {
    if (round > 0) {
      const int cx = x(rng), cy = y(rng);
      FillRect(g, cx, cy, cx + 12, cy + 2, Cell::kOccupied);  // a new wall
      cache.Update(g);
      ASSERT_TRUE(cache.field().last_change_local()) << "round " << round;
    }
    const VisibilityField& near = cache.field();
    const VisibilityField full(g);
    for (int iy = 0; iy < g.height(); ++iy) {
      for (int ix = 0; ix < g.width(); ++ix) {
        for (const double c : {3 * kIn, 6 * kIn, clearance_m}) {
          ASSERT_EQ(near.HasClearance(ix, iy, c), full.HasClearance(ix, iy, c))
              << "round " << round << " cell " << ix << "," << iy;
        }
      }
    }
    for (int k = 0; k < 20; ++k) {
      const Vec2 p = g.CellCenter(x(rng), y(rng));
      for (const Vec2& d : dirs) {
        ASSERT_NEAR(near.CastRay(p, d, 5.0), pe::CastRay(g, p, d, 5.0), 1e-9) << "round " << round;
      }
    }
    // The scoring field is the full one, up to date.
    EXPECT_NEAR(cache.Scoring(g).Score(In(20, 20), 180, 5.0), full.Score(In(20, 20), 180, 5.0),
                1e-9);
  }
}

TEST(VisibilityTest, ATightStartReusesItsFillOnlyFromTheSameCell) {
  // A robot against a wall stands in a cell without passage clearance: its fill starts from the
  // passable cells around it, so it holds for that cell only.
  OccupancyGrid g = Box(120, 80);
  const SeedSettings s;
  FieldCache fields(FieldCache::NearClearanceFor(s));
  fields.Update(g);
  CandidateCache cache;
  const Vec2 tight = In(3.5, 40.5);  // 3 in from the left wall, passage clearance is 6 in
  ASSERT_FALSE(fields.field().HasClearance(3, 40, s.passage_clearance_m));
  EXPECT_FALSE(cache.Update(fields.field(), tight, s).empty());
  cache.Update(fields.field(), tight + In(0.3, 0.3), s);  // the same cell
  EXPECT_EQ(cache.recomputed(), 1);
  cache.Update(fields.field(), In(3.5, 50.5), s);  // another tight cell
  EXPECT_EQ(cache.recomputed(), 2);
}

TEST(VisibilityTest, AFieldAssignedFromAnotherMapIsNotTakenForTheCachedOne) {
  // The cache keys on the field's content, not only on its change count: two fields built once
  // each have the same count.
  const OccupancyGrid open = Box(120, 80);
  OccupancyGrid split = open;
  FillRect(split, 60, 1, 61, 78, Cell::kOccupied);
  const SeedSettings s;
  VisibilityField field(open);
  CandidateCache cache;
  EXPECT_TRUE(cache.Update(field, In(20, 40), s).Contains(In(100, 40)));
  field = VisibilityField(split);
  EXPECT_FALSE(cache.Update(field, In(20, 40), s).Contains(In(100, 40)));
  // And a local change applied to another map's field is not shrunk into the cached sets.
  VisibilityField other(open);
  cache.Update(other, In(20, 40), s);
  other = VisibilityField(split);
  const std::vector<CellIndex> wall{{30, 10}, {30, 11}};
  other.AddBlocked(wall);
  EXPECT_FALSE(cache.Update(other, In(20, 40), s).Contains(In(100, 40)));
}

// The seed choice against a plain reference: every seed drawn as Algorithm 3 draws them, scored in
// full as the sum, in ray order, of single rays cast one at a time (VisibilityField::CastRay, the
// one-ray march, no vector code, no pruning), the best kept with the first-drawn tie rule. The
// fast path (pruned, reordered, vectorised where the CPU has it) must choose the same seed with
// the same score, bit for bit, on random beliefs (with unknown regions) and robot poses.
void ExpectTheReferenceChoice(std::uint64_t last_seed, bool vector_march) {
  const SeedSettings settings;
  const std::vector<Vec2> dirs = RayDirections(settings.rays);
  const auto reference_score = [&](const VisibilityField& field, const Vec2& p) {
    double sum = 0.0;
    for (const Vec2& d : dirs) sum += field.CastRay(p, d, settings.max_range_m);
    return sum;
  };
  int chosen = 0;
  for (std::uint64_t seed = 1; seed <= last_seed; ++seed) {
    const OccupancyGrid g = RandomField(300, seed);
    VisibilityField field(g);
    field.set_vector_march(vector_march);
    std::mt19937_64 pose_rng(seed);
    std::uniform_real_distribution<double> coord(0.0, 300 * kIn);
    const Vec2 robot(coord(pose_rng), coord(pose_rng));
    const ReachableSet reach(field, robot, settings.passage_clearance_m, settings.start_radius_m);
    const SeedCandidates cands(field, reach, settings.seed_clearance_m);
    if (cands.empty()) continue;
    ++chosen;
    // The pursuer's unknown-area bonus has the same shape: a per-seed term added to the sum.
    const auto bonus = [](const Vec2& p) { return 3.0 * std::sin(40.0 * p.x()) + p.y(); };
    for (int variant = 0; variant < 3; ++variant) {
      std::mt19937_64 rng(seed * 1000 + static_cast<std::uint64_t>(variant));
      std::mt19937_64 same = rng;
      const bool maximise = variant != 2;
      const std::optional<VisibilityChoice> fast =
          variant == 0   ? MaxVisibility(field, cands, settings, rng)
          : variant == 1 ? MaxVisibility(field, cands, settings, rng, bonus)
                         : MinVisibility(field, cands, settings, rng);
      ASSERT_TRUE(fast.has_value());
      std::optional<VisibilityChoice> ref;
      for (const Vec2& p : cands.Uniform(settings.num_seeds, same)) {
        const double score = reference_score(field, p) + (variant == 1 ? bonus(p) : 0.0);
        if (!ref || (maximise ? score > ref->score : score < ref->score)) {
          ref = VisibilityChoice{p, score};
        }
      }
      EXPECT_EQ(fast->point, ref->point) << "seed " << seed << " variant " << variant;
      EXPECT_EQ(fast->score, ref->score) << "seed " << seed << " variant " << variant;
    }
  }
  EXPECT_GE(chosen, static_cast<int>(last_seed / 2));
}

TEST(VisibilityTest, FastSeedChoiceEqualsAPlainReference) {
  ExpectTheReferenceChoice(100, /*vector_march=*/true);
}

// The same with the scalar march (what CPUs without the vector march run).
TEST(VisibilityTest, ScalarSeedChoiceEqualsAPlainReference) {
  ExpectTheReferenceChoice(30, /*vector_march=*/false);
}

// The vector march is a setting of each field, on by default: setting it on one field leaves the
// others alone, rebuilding keeps it, a near field built from a full one keeps its own, and it
// changes no length.
TEST(VisibilityTest, VectorMarchIsAFieldSetting) {
  const OccupancyGrid g = RandomField(120, 3);
  VisibilityField vector(g);
  VisibilityField scalar(g);
  scalar.set_vector_march(false);
  EXPECT_TRUE(vector.vector_march());
  EXPECT_FALSE(scalar.vector_march());
  scalar.Build(g);
  EXPECT_FALSE(scalar.vector_march());
  VisibilityField near = VisibilityField::Near(0.3);
  EXPECT_TRUE(near.vector_march());
  near.BuildFrom(scalar);
  EXPECT_TRUE(near.vector_march());
  near.set_vector_march(false);
  near.BuildFrom(vector);
  EXPECT_FALSE(near.vector_march());
  const RayTable table(RayDirections(180));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 120 * kIn);
  std::vector<double> a(table.size()), b(table.size());
  for (int k = 0; k < 20; ++k) {
    const Vec2 p(coord(rng), coord(rng));
    vector.CastRays(p, table, 2.0, a);
    scalar.CastRays(p, table, 2.0, b);
    for (std::size_t i = 0; i < table.size(); ++i) ASSERT_EQ(a[i], b[i]) << "ray " << i;
  }
}

// Many rays at once (the vectorised march where the CPU has it) give each ray's single-ray length
// bit for bit, with fewer rays than lanes, more, and from off the map; and so does a bounded
// march, which takes the rays in another order.
TEST(VisibilityTest, CastRaysEqualsSingleRaysBitForBit) {
  const OccupancyGrid g = RandomField(300, 23);
  const VisibilityField field(g);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-0.2, 300 * kIn + 0.2);
  for (const int n : {1, 7, 16, 24, 25, 37, 180, 191, 256, 300, 1000}) {
    const std::vector<Vec2> dirs = RayDirections(n);
    const RayTable table(dirs);
    std::vector<double> out(dirs.size());
    for (int i = 0; i < 50; ++i) {
      const Vec2 o(coord(rng), coord(rng));
      field.CastRays(o, table, 240 * kIn, out);
      double sum = 0.0;
      for (std::size_t k = 0; k < dirs.size(); ++k) {
        const double single = field.CastRay(o, dirs[k], 240 * kIn);
        ASSERT_EQ(out[k], single) << "ray " << k << " of " << n;
        sum += single;
      }
      EXPECT_EQ(field.Score(o, table, 240 * kIn), sum);
      // Bounded, with bounds it never reaches (the rays taken in another order): the same sum.
      EXPECT_EQ(field.BoundedScore(o, table, 240 * kIn, {-1.0, 1e300}), sum);
    }
  }
}

}  // namespace
}  // namespace pe::behaviour
