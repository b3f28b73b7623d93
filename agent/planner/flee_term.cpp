#include "agent/planner/flee_term.hpp"

#include <algorithm>
#include <cmath>

namespace pe::planner {
namespace {

// Points along the path are tested this far apart [m] (two inches).
constexpr double kSampleStepM = 0.0508;

}  // namespace

SightBreakingTurnTerm::SightBreakingTurnTerm(int knots, const OccupancyGrid& belief,
                                             const Vec2& threat, double horizon_m)
    : knots_(knots), belief_(&belief), threat_(threat), horizon_m_(horizon_m) {}

bool SightBreakingTurnTerm::Hidden(const Vec2& p) const {
  const Vec2 v = p - threat_;
  const double d = v.norm();
  if (d < 1e-9) return false;
  // Blocked short of p by more than a cell: an obstacle stands between.
  return CastRay(*belief_, threat_, v / d, d) < d - belief_->resolution_m();
}

double SightBreakingTurnTerm::HiddenAfterM(const Path& path) const {
  double walked = 0.0;
  for (int i = 0; i + 1 < path.size && walked < horizon_m_; ++i) {
    const Vec2 a = path.knots[i];
    const Vec2 b = path.knots[i + 1];
    const double len = (b - a).norm();
    for (double s = 0.0; s < len && walked + s < horizon_m_; s += kSampleStepM) {
      if (Hidden(a + (b - a) * (s / len))) return walked + s;
    }
    walked += len;
  }
  return horizon_m_;
}

double SightBreakingTurnTerm::Value(const Path& path) const {
  if (path.size < 2) return 0.0;
  const Vec2 first = path.knots[1] - path.knots[0];
  const Vec2 away = path.knots[0] - threat_;
  if (first.norm() < 1e-9 || away.norm() < 1e-9) return 0.0;
  const double leaving = first.normalized().dot(away.normalized());
  if (leaving <= 0.0) return 0.0;  // a turn towards the pursuer earns nothing
  double arc = 0.0;
  const int n = std::min(knots_, path.size - 1);
  for (int i = 0; i < n; ++i) arc += path.knot_arc_m[i];
  if (arc <= 0.0) return 0.0;
  const double soon = 1.0 - HiddenAfterM(path) / horizon_m_;
  return arc * soon * leaving;
}

}  // namespace pe::planner
