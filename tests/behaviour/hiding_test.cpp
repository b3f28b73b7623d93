#include "agent/behaviour/hiding.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace pe::behaviour {
namespace {

constexpr double kIn = kMetresPerInch;

// A 300 x 300 in room, free but for the walls a test adds, and the hiding-point query on it
// against a pursuer last seen at `threat`, from an evader at `here`.
struct Room {
  OccupancyGrid belief{300, 300, kIn, Vec2::Zero(), Cell::kFree};
  // Occupied cells x0..x1, y0..y1 [in].
  void Wall(int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) belief.Set(x, y, Cell::kOccupied);
    }
  }
  std::optional<VisibilityChoice> Hide(const Vec2& threat, const Vec2& here, std::uint64_t seed,
                                       double threat_reach_m = 0.0,
                                       const std::optional<Vec2>& forward = std::nullopt) const {
    const VisibilityField field(belief);
    const SeedSettings ss;
    const ReachableSet reach(field, here, ss.passage_clearance_m, ss.start_radius_m);
    const SeedCandidates cands(field, reach, ss.seed_clearance_m);
    const WatchPoints watch = ThreatWatchPoints(field, threat, 30 * kIn, HidingSettings{});
    std::mt19937_64 rng(seed);
    return LeastVisibleFrom(field, cands, ss, watch, here, threat, rng, 0.0, threat_reach_m,
                            forward);
  }
};

// A 300 x 300 in room with a wall across its middle from x = 0 to 200 in (y in [145, 155] in),
// open on the right. The pursuer was seen at the bottom left, the evader stands bottom right.
TEST(Hiding, TheHidingPointIsOutOfSightOfWhereThePursuerCanBe) {
  Room room;
  room.Wall(0, 145, 200, 155);
  const Vec2 threat(50 * kIn, 60 * kIn);
  const Vec2 here(250 * kIn, 60 * kIn);
  const std::optional<VisibilityChoice> hide = room.Hide(threat, here, 1);
  ASSERT_TRUE(hide.has_value());
  const VisibilityField field(room.belief);
  // Behind the wall: no line of sight from the last sighting, and not towards it.
  EXPECT_GT(hide->point.y(), 155 * kIn);
  EXPECT_FALSE(field.LineOfSight(threat, hide->point));
  EXPECT_LT(hide->score, 1.0);  // sees none of the watch points
  const Vec2 to_hide = (hide->point - here).normalized();
  EXPECT_LT(to_hide.dot((threat - here).normalized()), std::cos(DegToRad(30.0)));
}

// Two hiding places out of the pursuer's sight: a pocket south-west of the evader, off to the
// pursuer's side (outside the 30 degree cone towards it), and one north-east, beyond the evader;
// the far south-east corner is nearly out of sight too (beyond the vision range). The evader hides
// beyond itself (east of it here): running back past the pursuer's side to hide turned it round in
// front of the pursuer. The least visible point alone is in the south-west pocket.
TEST(Hiding, TheEvaderHidesBeyondItselfNotOffToThePursuersSide) {
  Room room;
  room.Wall(40, 60, 160, 65);  // a pocket south-west of the evader, open to the east only
  room.Wall(40, 0, 45, 65);
  room.Wall(200, 150, 205, 299);  // shields the north-east corner (x > 205)
  room.Wall(205, 150, 260, 155);  // (entered from the right)
  const Vec2 threat(40 * kIn, 160 * kIn);
  const Vec2 here(160 * kIn, 120 * kIn);
  int beyond = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::optional<VisibilityChoice> hide = room.Hide(threat, here, seed, 10 * kIn);
    ASSERT_TRUE(hide.has_value());
    beyond += (hide->point - here).dot(threat - here) < 0.0;
  }
  EXPECT_EQ(beyond, 5);
}

// Beyond a wall with one opening (x = 200-205 in, open at y 140-160 in), two hiding places out of
// the pursuer's sight, both beyond the evader and reached first: north-east and south-east. The
// south-east one is the more sheltered (a wall inside it), so by openness alone it wins. An
// evader facing north hides ahead of itself, north-east; facing south, south-east: a hiding point
// behind a fleeing evader that is no better hidden only turns it round.
TEST(Hiding, AmongHidingPointsAsGoodTheEvaderTakesOneAhead) {
  Room room;
  room.Wall(200, 0, 205, 139);
  room.Wall(200, 161, 205, 299);
  room.Wall(240, 95, 299, 100);  // shelters the south-east corner
  const Vec2 threat(40 * kIn, 150 * kIn);
  const Vec2 here(150 * kIn, 150 * kIn);
  int north_facing_north = 0, north_facing_south = 0, north_unoriented = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto hide_y = [&](const std::optional<Vec2>& forward) {
      const std::optional<VisibilityChoice> hide = room.Hide(threat, here, seed, 10 * kIn, forward);
      EXPECT_TRUE(hide.has_value());
      EXPECT_GT(hide->point.x(), 205 * kIn);  // beyond the wall
      return hide->point.y();
    };
    north_facing_north += hide_y(Vec2(0.0, 1.0)) > here.y();
    north_facing_south += hide_y(Vec2(0.0, -1.0)) > here.y();
    north_unoriented += hide_y(std::nullopt) > here.y();
  }
  EXPECT_EQ(north_facing_north, 5);
  EXPECT_EQ(north_facing_south, 0);
  EXPECT_EQ(north_unoriented, 0) << "the sheltered south-east corner wins on openness alone";
}

}  // namespace
}  // namespace pe::behaviour
