#pragma once
// The evader's flee reward (docs/DESIGN.md section 10): the paper's "paths that
// provide for immediate turns with the purpose being to break line of sight from the pursuer".
// The value is the apex arc at the first `knots` knots (as EarlyTurnTerm), paid only
//  - as far as the path puts a known obstacle between the evader and the pursuer's last seen
//    position soon: times (1 - s / horizon_m), where s is the distance along the path to the
//    first point hidden from the pursuer (0 beyond the horizon: a turn that hides nothing earns
//    nothing), and
//  - for a path that leaves away from the pursuer: times the cosine between the first segment and
//    the direction from the pursuer to the evader, 0 when it points towards the pursuer.
// Used with a negative weight (a reward). Sight is cast on the agent's belief (unknown is
// transparent, as for visibility).

#include "agent/planner/evaluation.hpp"
#include "common/grid.hpp"

namespace pe::planner {

class SightBreakingTurnTerm : public Term {
 public:
  // `belief` must outlive the term.
  SightBreakingTurnTerm(int knots, const OccupancyGrid& belief, const Vec2& threat,
                        double horizon_m);
  double Value(const Path& path) const override;
  std::string name() const override { return "flee_sight_break"; }

  // Distance along the path to its first point hidden from the threat, or horizon_m when none
  // within it.
  double HiddenAfterM(const Path& path) const;

 private:
  bool Hidden(const Vec2& p) const;

  int knots_;
  const OccupancyGrid* belief_;
  Vec2 threat_;
  double horizon_m_;
};

}  // namespace pe::planner
