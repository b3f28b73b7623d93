#include "agent/behaviour/hiding.hpp"

#include <gtest/gtest.h>

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;

// A 300 x 300 in room with a wall across its middle from x = 0 to 200 in (y in [145, 155] in),
// open on the right. The pursuer was seen at the bottom left, the evader stands bottom right.
TEST(Hiding, TheHidingPointIsOutOfSightOfWhereThePursuerCanBe) {
  OccupancyGrid belief(300, 300, kIn, Vec2::Zero(), Cell::kFree);
  for (int y = 145; y <= 155; ++y) {
    for (int x = 0; x <= 200; ++x) belief.Set(x, y, Cell::kOccupied);
  }
  const VisibilityField field(belief);
  const Vec2 threat(50 * kIn, 60 * kIn);
  const Vec2 here(250 * kIn, 60 * kIn);
  SeedSettings ss;
  const ReachableSet reach(field, here, ss.passage_clearance_m, ss.start_radius_m);
  const SeedCandidates cands(field, reach, ss.seed_clearance_m);
  const WatchPoints watch = ThreatWatchPoints(field, threat, 30 * kIn, HidingSettings{});
  std::mt19937_64 rng(1);
  const std::optional<VisibilityChoice> hide =
      LeastVisibleFrom(field, cands, ss, watch, here, threat, rng);
  ASSERT_TRUE(hide.has_value());
  // Behind the wall: no line of sight from the last sighting, and not towards it.
  EXPECT_GT(hide->point.y(), 155 * kIn);
  EXPECT_FALSE(field.LineOfSight(threat, hide->point));
  EXPECT_LT(hide->score, 1.0);  // sees none of the watch points
  const Vec2 to_hide = (hide->point - here).normalized();
  EXPECT_LT(to_hide.dot((threat - here).normalized()), std::cos(DegToRad(30.0)));
}

}  // namespace
}  // namespace pe::behaviour
