#include "agent/planner/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pe::planner {

FootprintRadii FootprintRadii::For(const TriangleShape& shape, double margin_m) {
  const double apex = shape.apex_distance_m();
  const Vec2 rear(-shape.length_m / 3.0, shape.base_m / 2.0);
  const double r_rear = rear.norm();
  FootprintRadii r;
  r.band_m = shape.base_m / 2.0 + margin_m;
  r.inner_m = r_rear + margin_m;
  r.outer_m = std::max(apex, r_rear) + margin_m;
  // The front edge rear -> apex leaves the r_rear disc again at t* = -2 rear.(apex-rear)/|..|^2.
  const Vec2 a(apex, 0.0);
  const Vec2 e = a - rear;
  const double t = std::clamp(-2.0 * rear.dot(e) / e.squaredNorm(), 0.0, 1.0);
  const Vec2 q = rear + t * e;
  // Widened so that the margin holds sideways too.
  r.beta_rad =
      apex > r_rear ? std::atan2(std::abs(q.y()), q.x()) + std::asin(margin_m / r.inner_m) : kPi;
  return r;
}

namespace {

// CellWalk over the clearance map's cells, from a to b; visit(ix, iy, t_enter_m) returns true to
// stop.
template <typename Visit>
void Traverse(const ClearanceMap& map, const Vec2& a, const Vec2& b, Visit&& visit) {
  const double res = map.resolution_m();
  const double gx = (a.x() - map.origin().x()) / res;
  const double gy = (a.y() - map.origin().y()) / res;
  const Vec2 d = b - a;
  const double len = d.norm() / res;
  if (len <= 0.0) {
    visit(static_cast<int>(std::floor(gx)), static_cast<int>(std::floor(gy)), 0.0);
    return;
  }
  CellWalk w(gx, gy, d.x() / (len * res), d.y() / (len * res));
  while (w.t <= len) {
    if (visit(w.ix, w.iy, w.t * res)) return;
    w.Step();
  }
}

}  // namespace

FootprintChecker::Hits FootprintChecker::SegmentCollisions(const Vec2& a, const Vec2& b) const {
  return SegmentCollisionsBelow(a, b, std::numeric_limits<long>::max());
}

FootprintChecker::Hits FootprintChecker::SegmentCollisionsBelow(const Vec2& a, const Vec2& b,
                                                                long bound) const {
  Hits hits;
  bool inside = false;
  Traverse(*map_, a, b, [&](int ix, int iy, double) {
    const bool blocked = map_->BandBlocked(ix, iy);
    hits.runs += blocked && !inside;
    hits.cells += blocked;
    inside = blocked;
    return blocked && Score(hits) >= bound;
  });
  return hits;
}

std::optional<Vec2> FootprintChecker::FirstBlocked(const Vec2& a, const Vec2& b) const {
  std::optional<Vec2> hit;
  Traverse(*map_, a, b, [&](int ix, int iy, double) {
    if (!map_->BandBlocked(ix, iy)) return false;
    hit = map_->CellCentre(ix, iy);
    return true;
  });
  return hit;
}

double FootprintChecker::FreeRun(const Vec2& a, const Vec2& dir, double max_m) const {
  double run = max_m;
  Traverse(*map_, a, a + max_m * dir, [&](int ix, int iy, double t_enter_m) {
    if (!map_->BandBlocked(ix, iy)) return false;
    run = t_enter_m;
    return true;
  });
  return run;
}

FootprintChecker::Run FootprintChecker::InitialRun(const Vec2& a, const Vec2& b) const {
  Run run;
  bool ended = false;
  Traverse(*map_, a, b, [&](int ix, int iy, double t_enter_m) {
    if (!map_->BandBlocked(ix, iy)) {
      run.end_m = t_enter_m;
      ended = true;
      return true;
    }
    ++run.cells;
    return false;
  });
  if (!ended) run.end_m = (b - a).norm();
  return run;
}

bool FootprintChecker::TurnFree(const Vec2& p, double h_in_rad, double h_out_rad) const {
  const double c = map_->ClearanceLowerBound(p);
  if (c >= radii_.outer_m) return true;
  if (c < radii_.inner_m) return false;
  // Only the apex sector can meet an obstacle: look at the occupied cells within outer_m.
  const double turn = WrapAngle(h_out_rad - h_in_rad);
  const double mid = h_in_rad + 0.5 * turn;
  const double half_width = 0.5 * std::abs(turn) + radii_.beta_rad;
  const double cm = std::cos(mid), sm = std::sin(mid);
  const double res = map_->resolution_m();
  const double hd = 0.5 * std::sqrt(2.0) * res;
  const double reach = radii_.outer_m + hd;
  const CellIndex lo = map_->WorldToCell(p - Vec2(reach, reach));
  const CellIndex hi = map_->WorldToCell(p + Vec2(reach, reach));
  for (int iy = lo.y; iy <= hi.y; ++iy) {
    for (int ix = lo.x; ix <= hi.x; ++ix) {
      if (!map_->Occupied(ix, iy)) continue;
      const Vec2 v = map_->CellCentre(ix, iy) - p;
      const double rc = v.norm();
      if (rc - hd > radii_.outer_m) continue;
      if (rc <= hd) return false;
      const double pad = std::asin(hd / rc);
      // Angle of the cell centre relative to the sector's middle.
      const double rel = std::atan2(-sm * v.x() + cm * v.y(), cm * v.x() + sm * v.y());
      if (std::abs(rel) <= half_width + pad) return false;
    }
  }
  return true;
}

}  // namespace pe::planner
