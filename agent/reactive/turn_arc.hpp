#pragma once
// Turning round on an arc instead of on the spot. A turn in place reverses the robot's travel
// where it stands, so the 1 s windows round it have almost no net displacement: about 1.2 s of
// stalled time for every turn round (#14), and the plan turns the robot round a few times an
// episode as the map fills in. Turning about a centre `radius_m` to one side carries the robot
// across a circle of diameter 2 radius_m instead, so no window stalls once that diameter is over
// a fifth of the top speed times 1 s. The sweep is wider than a turn in place, so the arc is
// taken only where the belief holds no obstacle in it.

#include "agent/diff_drive.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {

// The twist that turns towards `side` (+1 left, -1 right) about the point radius_m to that side
// of the pose, with the outer wheel at full speed.
Twist ArcTurnTwist(int side, double radius_m, const DriveGeometry& geometry);

// Whether turning that way sweeps only cells the belief does not hold as obstacles (unknown cells
// count as free, as they do for the planner). The sweep of a whole turn is the disk about the
// turn's centre through the body's farthest vertex; off the grid counts as an obstacle.
bool ArcTurnClear(const OccupancyGrid& belief, const Pose2& pose, const TriangleShape& footprint,
                  int side, double radius_m);

}  // namespace pe::agent
