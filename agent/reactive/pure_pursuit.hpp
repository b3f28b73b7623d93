#pragma once
// Path following for differential drive: a carrot (pure-pursuit) law. The carrot is the point one
// lookahead distance further along the path than the point of the path closest to the robot; the
// robot drives on the arc through it (curvature 2 sin(alpha) / distance), and turns in place when
// the carrot is more than 60 degrees off its heading.

#include <vector>

#include "agent/diff_drive.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

// The carrot on the polyline pose -> knots[0] -> ... (the last knot when the path is shorter).
Vec2 CarrotPoint(const Vec2& position, const std::vector<Vec2>& knots, double lookahead_m);

// The point's bearing off the heading [rad], in [-pi, pi].
double BearingOff(const Pose2& pose, const Vec2& point);

// Twist towards a carrot already found: the arc through it at full speed, or a turn in place
// when it is more than 60 degrees off the heading; zero at the carrot.
Twist SteerToCarrot(const Pose2& pose, const Vec2& carrot, const DriveGeometry& geometry);

// Twist towards the path's carrot (SteerToCarrot of CarrotPoint); zero when the path is empty.
Twist PurePursuit(const Pose2& pose, const std::vector<Vec2>& knots, double lookahead_m,
                  const DriveGeometry& geometry);

// Twist that drives backwards to target: turns in place until the rear faces it within 60
// degrees, then drives the arc through it at half speed.
Twist ReversePursuit(const Pose2& pose, const Vec2& target, const DriveGeometry& geometry);

// Twist that turns to a heading (turn in place when more than 60 degrees off), at full speed
// otherwise.
Twist SteerToHeading(const Pose2& pose, double heading_rad, const DriveGeometry& geometry);

}  // namespace pe::agent
