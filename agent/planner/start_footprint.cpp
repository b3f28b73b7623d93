#include "agent/planner/start_footprint.hpp"

#include <algorithm>
#include <cmath>

namespace pe::planner {

bool StartFootprint::PoseFree(const Pose2& pose) const {
  const Triangle tri = TriangleVertices(pose, robot_);
  Vec2 lo = tri[0], hi = tri[0];
  for (const Vec2& v : tri) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const CellIndex clo = map_->WorldToCell(lo), chi = map_->WorldToCell(hi);
  const double half = 0.5 * map_->resolution_m();
  for (int iy = clo.y; iy <= chi.y; ++iy) {
    for (int ix = clo.x; ix <= chi.x; ++ix) {
      if (!map_->Occupied(ix, iy)) continue;
      const Vec2 c = map_->CellCentre(ix, iy);
      if (TriangleIntersectsBox(tri, c - Vec2(half, half), c + Vec2(half, half))) return false;
    }
  }
  return true;
}

bool StartFootprint::TurnFree(const Vec2& p, double h_in_rad, double h_out_rad) const {
  const double turn = WrapAngle(h_out_rad - h_in_rad);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / kTurnStepRad)));
  for (int k = 0; k <= steps; ++k) {
    if (!PoseFree({p.x(), p.y(), h_in_rad + turn * k / steps})) return false;
  }
  return true;
}

FootprintChecker::Hits StartFootprint::SegmentHits(const Vec2& a, const Vec2& b, double h_rad,
                                                   FootprintChecker::Hits hits) const {
  if (hits.runs == 0) return hits;
  const FootprintChecker::Run run = checker_->InitialRun(a, b);
  if (run.cells == 0) return hits;
  const double len = (b - a).norm();
  if (len <= 0.0) return hits;
  const Vec2 dir = (b - a) / len;
  // Up to where the run ends, and one step beyond (the first free cell's edge).
  const double step = 0.5 * map_->resolution_m();
  const double until = std::min(len, run.end_m + step);
  for (double s = 0.0;; s = std::min(until, s + step)) {
    const Vec2 p = a + s * dir;
    if (!PoseFree({p.x(), p.y(), h_rad})) return hits;
    if (s >= until) break;
  }
  hits.runs -= 1;
  hits.cells -= run.cells;
  return hits;
}

}  // namespace pe::planner
