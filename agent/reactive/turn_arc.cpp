#include "agent/reactive/turn_arc.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace pe::agent {
namespace {

Vec2 TurnCentre(const Pose2& pose, int side, double radius_m) {
  return pose.position() + side * radius_m * Vec2(-std::sin(pose.theta), std::cos(pose.theta));
}

}  // namespace

Twist ArcTurnTwist(int side, double radius_m, const DriveGeometry& g) {
  assert((side == 1 || side == -1) && radius_m >= 0.0);
  // Outer wheel: omega (radius + base/2) = max wheel speed.
  const double omega = g.max_wheel_speed_mps / (radius_m + g.wheel_base_m / 2.0);
  return {omega * radius_m, side * omega};
}

bool ArcTurnClear(const OccupancyGrid& belief, const Pose2& pose, const TriangleShape& footprint,
                  int side, double radius_m) {
  if (belief.cells().empty()) return false;
  const Vec2 centre = TurnCentre(pose, side, radius_m);
  double sweep_m = 0.0;
  for (const Vec2& v : TriangleVertices(pose, footprint)) {
    sweep_m = std::max(sweep_m, (v - centre).norm());
  }
  // Every cell that overlaps the disk: its centre within the radius plus half a cell diagonal.
  const double res = belief.resolution_m();
  const double reach_m = sweep_m + res * std::sqrt(0.5);
  const CellIndex lo = belief.WorldToCell(centre - Vec2(reach_m, reach_m));
  const CellIndex hi = belief.WorldToCell(centre + Vec2(reach_m, reach_m));
  for (int iy = lo.y; iy <= hi.y; ++iy) {
    for (int ix = lo.x; ix <= hi.x; ++ix) {
      if ((belief.CellCenter(ix, iy) - centre).squaredNorm() > reach_m * reach_m) continue;
      if (belief.IsOccupied(ix, iy)) return false;
    }
  }
  return true;
}

}  // namespace pe::agent
