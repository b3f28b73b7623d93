#include "agent/planner/flee_term.hpp"

#include <gtest/gtest.h>

namespace pe::planner {
namespace {

constexpr double kIn = kMetresPerInch;
constexpr double kApexM = 12 * kIn;  // the 18 x 12 in robot's apex distance

// The evader at (100, 100) in heading +x, the pursuer seen at (60, 100) in; a wall below and
// ahead of the evader, x in [100, 110] in, y in [0, 90] in.
struct Scene {
  OccupancyGrid belief{200, 200, kIn, Vec2::Zero(), Cell::kFree};
  Vec2 evader{100 * kIn, 100 * kIn};
  Vec2 pursuer{60 * kIn, 100 * kIn};
  Scene() {
    for (int y = 0; y <= 90; ++y) {
      for (int x = 100; x <= 110; ++x) belief.Set(x, y, Cell::kOccupied);
    }
  }
  // A two-segment path that turns at the evader towards `via` and goes on to `to` [in].
  Path Turning(const Vec2& via_in, const Vec2& to_in) const {
    Path p;
    p.size = 3;
    p.knots[0] = evader;
    p.knots[1] = via_in * kIn;
    p.knots[2] = to_in * kIn;
    const Vec2 d = p.knots[1] - p.knots[0];
    p.knot_arc_m[0] = kApexM * std::abs(std::atan2(d.y(), d.x()));  // from heading 0
    return p;
  }
};

TEST(FleeTerm, PaysForATurnThatHidesBehindAWallAndNothingForATurnTowardsThePursuer) {
  const Scene s;
  const SightBreakingTurnTerm term(2, s.belief, s.pursuer, 120 * kIn);
  // Down and right, behind the wall: hidden after a few inches.
  const Path hide = s.Turning({120, 70}, {150, 20});
  EXPECT_LT(term.HiddenAfterM(hide), 40 * kIn);
  EXPECT_GT(term.Value(hide), 0.0);
  // The same sharp turn the other way, back towards the pursuer: nothing.
  const Path towards = s.Turning({80, 70}, {60, 20});
  EXPECT_EQ(term.Value(towards), 0.0);
  // Up and away, where nothing hides it: a turn, but one that earns nothing.
  const Path open = s.Turning({120, 130}, {150, 180});
  EXPECT_GT(open.knot_arc_m[0], 0.0);
  EXPECT_DOUBLE_EQ(term.HiddenAfterM(open), 120 * kIn);
  EXPECT_EQ(term.Value(open), 0.0);
  // Hiding sooner pays more.
  const Path later = s.Turning({140, 95}, {150, 20});
  EXPECT_GT(term.HiddenAfterM(later), term.HiddenAfterM(hide));
}

TEST(FleeTerm, RaisingTheFleeWeightMakesThePlannerPreferTheTurnThatBreaksSight) {
  const Scene s;
  Evaluation eval(10.0, 0.02, 1.0, 2);
  eval.set_flee_term(std::make_shared<SightBreakingTurnTerm>(2, s.belief, s.pursuer, 120 * kIn));
  Path hide = s.Turning({120, 70}, {150, 20});
  Path straight = s.Turning({140, 100}, {180, 100});  // no turn, in sight all along
  for (Path* p : {&hide, &straight}) {
    p->length_m = (p->knots[1] - p->knots[0]).norm() + (p->knots[2] - p->knots[1]).norm();
    p->arc_m = p->knot_arc_m[0];
  }
  ASSERT_GT(hide.length_m, straight.length_m + 0.3);  // the hiding way is longer
  eval.set_flee_weight(0.0);
  EXPECT_LT(eval.Cost(straight), eval.Cost(hide));
  eval.set_flee_weight(4.0);
  EXPECT_LT(eval.Cost(hide), eval.Cost(straight));
  // The paper's plain early-turn reward pays the turn towards the pursuer as well; ours does not.
  Path towards = s.Turning({80, 70}, {60, 20});
  towards.length_m = hide.length_m;
  towards.arc_m = towards.knot_arc_m[0];
  EXPECT_LT(eval.Cost(hide), eval.Cost(towards));
  // The plain early-turn reward (the default term) pays the sharper turn back towards the
  // pursuer more than the one that hides.
  eval.set_flee_term(nullptr);
  EXPECT_LT(eval.Cost(towards), eval.Cost(hide));
}

}  // namespace
}  // namespace pe::planner
