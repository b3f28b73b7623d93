// The simulator's fast ray caster must answer exactly as the plain traversal does (CastRay), on
// open space, clutter, one-pixel diagonal walls, the map border, and from inside obstacles.
#include "common/ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/distance_transform.hpp"

namespace pe {
namespace {

OccupancyGrid ClutteredMap(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  OccupancyGrid g(160, 120, 0.0254, Vec2(-1.0, 0.5), Cell::kFree);
  std::uniform_int_distribution<int> x(0, g.width() - 1), y(0, g.height() - 1), len(3, 60);
  for (int i = 0; i < 12; ++i) {  // boxes
    const int x0 = x(rng), y0 = y(rng), w = len(rng) / 4, h = len(rng) / 4;
    for (int yy = y0; yy < std::min(g.height(), y0 + h); ++yy) {
      for (int xx = x0; xx < std::min(g.width(), x0 + w); ++xx) g.Set(xx, yy, Cell::kOccupied);
    }
  }
  for (int i = 0; i < 8; ++i) {  // one-pixel diagonal walls, both slopes
    const int x0 = x(rng), y0 = y(rng), n = len(rng), sy = i % 2 ? 1 : -1;
    for (int k = 0; k < n; ++k) {
      if (g.InBounds(x0 + k, y0 + sy * k)) g.Set(x0 + k, y0 + sy * k, Cell::kOccupied);
    }
  }
  return g;
}

TEST(DistanceTransform, MatchesBruteForce) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 1 + static_cast<int>(rng() % 23), h = 1 + static_cast<int>(rng() % 17);
    std::vector<std::uint8_t> site(static_cast<std::size_t>(w * h));
    for (auto& s : site) s = rng() % 9 == 0;
    const std::vector<float> d = DistanceToSites(site, w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        double best = INFINITY;
        for (int sy = 0; sy < h; ++sy) {
          for (int sx = 0; sx < w; ++sx) {
            if (site[sy * w + sx]) best = std::min(best, std::hypot(sx - x, sy - y));
          }
        }
        if (std::isinf(best)) {
          ASSERT_TRUE(std::isinf(d[y * w + x])) << "trial " << trial << ": no sites at all";
        } else {
          ASSERT_NEAR(d[y * w + x], best, 1e-4) << "trial " << trial << " cell " << x << "," << y;
        }
      }
    }
  }
}

TEST(StaticRayCaster, GivesCastRaysAnswerOnEveryRay) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const OccupancyGrid g = ClutteredMap(seed);
    const StaticRayCaster caster(g);
    std::mt19937_64 rng(seed * 77);
    std::uniform_real_distribution<double> ux(g.origin().x() - 0.1, g.origin().x() + g.width_m());
    std::uniform_real_distribution<double> uy(g.origin().y() - 0.1, g.origin().y() + g.height_m());
    std::uniform_real_distribution<double> ua(-kPi, kPi), ur(0.0, 6.0);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
      Vec2 origin(ux(rng), uy(rng));
      if (i % 4 == 0) origin = g.CellCenter(g.WorldToCell(origin));  // exact corner crossings
      // Every fourth ray along an axis or a diagonal, where ties between steps happen.
      const double a = i % 4 == 1 ? std::round(ua(rng) / (kPi / 4)) * (kPi / 4) : ua(rng);
      const Vec2 dir(std::cos(a), std::sin(a));
      const double range = ur(rng);
      const double want = CastRay(g, origin, dir, range);
      const double got = caster.Cast(origin, dir, range);
      hits += want < range;
      ASSERT_NEAR(got, want, 1e-9) << "seed " << seed << " ray " << i << " from " << origin.x()
                                   << "," << origin.y() << " at " << a << " rad, range " << range;
    }
    EXPECT_GT(hits, 5000) << "the maps should stop many rays";
  }
}

TEST(StaticRayCaster, ADiagonalWallStopsEveryRayThatCrossesIt) {
  OccupancyGrid g(100, 100, 0.01, Vec2::Zero(), Cell::kFree);
  for (int k = 0; k < 100; ++k) g.Set(k, 99 - k, Cell::kOccupied);  // anti-diagonal
  const StaticRayCaster caster(g);
  const Vec2 origin(0.2, 0.2);  // below the wall
  for (int i = 0; i < 720; ++i) {
    const double a = -kPi + i * kPi / 360.0;
    const Vec2 dir(std::cos(a), std::sin(a));
    const double d = caster.Cast(origin, dir, 5.0);
    const Vec2 end = origin + d * dir;
    EXPECT_LT(d, 5.0) << "ray at " << a << " rad left the map";
    // The ray stops at the wall or at the map's border, never beyond the wall.
    EXPECT_LE(end.x() + end.y(), 1.0 + 0.02) << "ray at " << a << " rad crossed the wall";
  }
}

}  // namespace
}  // namespace pe
