#pragma once
// Where the robot stands is a fact, not a plan. The footprint checks (footprint.hpp) are
// conservative and keep a safety margin, so a robot that has come within that margin of an
// obstacle (pure pursuit cutting a corner, Algorithm 2 swerving, a wall first seen up close) finds
// every path colliding at knot 0: the turn there needs the whole rear-corner disc clear, the first
// segment starts inside the margin band. The planner then offers no way out and the robot stalls
// until the stuck detector fires (docs/DESIGN.md section 14). So at knot 0 only, a check that
// fails conservatively is settled exactly: the true triangle, without the margin, swept through
// the turn in small steps, and along the first segment until it leaves the margin band.

#include "agent/planner/clearance_map.hpp"
#include "agent/planner/footprint.hpp"
#include "common/geometry.hpp"

namespace pe::planner {

class StartFootprint {
 public:
  StartFootprint(const TriangleShape& robot, const FootprintChecker& checker,
                 const ClearanceMap& map)
      : robot_(robot), checker_(&checker), map_(&map) {}

  // True when the exact triangle at p clears every occupied cell at each heading of the turn
  // from h_in to h_out (the shorter way round), stepped by at most kTurnStepRad.
  bool TurnFree(const Vec2& p, double h_in_rad, double h_out_rad) const;
  // The hits of the segment a->b (heading h_rad) that a conservative check found, less the run
  // the segment starts in when the exact triangle clears every occupied cell along that run.
  FootprintChecker::Hits SegmentHits(const Vec2& a, const Vec2& b, double h_rad,
                                     FootprintChecker::Hits hits) const;

  static constexpr double kTurnStepRad = 3.0 * kPi / 180.0;

 private:
  bool PoseFree(const Pose2& pose) const;

  TriangleShape robot_;
  const FootprintChecker* checker_;
  const ClearanceMap* map_;
};

}  // namespace pe::planner
