#pragma once
// Conservative footprint checks of the triangle robot against the clearance map.
//
// Motion model (the paper's): at each knot the robot turns in place about its centroid to face
// the next knot, then drives straight to it.
// - Driving straight from a to b, the triangle (heading along the segment) sweeps points within
//   base/2 of the segment, plus the parts that stick out beyond a (the rear, inside the robot's
//   footprint at a) and beyond b (the apex, inside the footprint at b). So a segment is free when
//   every point of it is more than base/2 (+ margin) from every obstacle: SegmentFree.
// - Turning at p from h_in to h_out sweeps the disc of radius r_rear (the rear corners' distance)
//   plus, beyond r_rear, only the apex region, which lies within +-beta of the heading (beta is the
//   angle at which the front edges leave the r_rear disc; 8.1 deg for the 18x12 in triangle). So a
//   turn is free when the disc of r_rear is clear and no obstacle lies in the sector of radius
//   apex_distance over [h_in, h_out] widened by beta: TurnFree. Standing at the goal is a turn
//   of zero angle.
// All checks are conservative: a cell counts whole, and centre distances are lowered by half a
// cell's diagonal, so "free" here is free for the exact triangle (tests check this against
// TriangleHitsOccupied); the price is up to ~0.7 cell of extra clearance.

#include <optional>

#include "agent/planner/clearance_map.hpp"
#include "common/geometry.hpp"

namespace pe::planner {

// Radii the checks need, from the robot's shape and the safety margin.
struct FootprintRadii {
  double band_m;    // half the base width + margin
  double inner_m;   // rear-corner radius + margin
  double outer_m;   // apex distance + margin (>= inner_m)
  double beta_rad;  // half-angle of the apex region beyond inner_m

  static FootprintRadii For(const TriangleShape& shape, double margin_m);
};

class FootprintChecker {
 public:
  FootprintChecker(const FootprintRadii& radii, const ClearanceMap& map)
      : radii_(radii), map_(&map) {}

  const FootprintRadii& radii() const { return radii_; }

  // True when the robot, heading along a->b, can drive from a to b.
  bool SegmentFree(const Vec2& a, const Vec2& b) const { return SegmentCollisions(a, b).runs == 0; }
  // Separate collisions (runs of band-blocked cells) along a->b, and how many cells they cover.
  struct Hits {
    int runs = 0;
    int cells = 0;
  };
  Hits SegmentCollisions(const Vec2& a, const Vec2& b) const;
  // Collisions ranked: fewer runs first, then fewer cells.
  static long Score(const Hits& h) { return static_cast<long>(h.runs) * 100000 + h.cells; }
  // SegmentCollisions, but the walk stops once Score reaches `bound` (a candidate that cannot win
  // anyway): the hits counted so far, whose Score is then >= bound. Below the bound, exact.
  Hits SegmentCollisionsBelow(const Vec2& a, const Vec2& b, long bound) const;
  // Centre of the first band-blocked cell met going from a to b, if any.
  std::optional<Vec2> FirstBlocked(const Vec2& a, const Vec2& b) const;
  // How far the robot can drive from a along the unit vector dir before its centre line meets a
  // band-blocked cell (where that cell begins), up to max_m; 0 when a's own cell is blocked.
  double FreeRun(const Vec2& a, const Vec2& dir, double max_m) const;
  // True when the robot at p can turn from heading h_in to h_out (shorter way round).
  bool TurnFree(const Vec2& p, double h_in_rad, double h_out_rad) const;
  // The run of band-blocked cells that a->b starts in: where along the segment it ends [m] and
  // how many cells it covers. {0, 0} when a's own cell is not band-blocked.
  struct Run {
    double end_m = 0.0;
    int cells = 0;
  };
  Run InitialRun(const Vec2& a, const Vec2& b) const;

 private:
  FootprintRadii radii_;
  const ClearanceMap* map_;
};

}  // namespace pe::planner
