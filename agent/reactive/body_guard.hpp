#pragma once
// The body guard: keeps the body's corners off known obstacles. The simulator, like a bumper,
// refuses a whole move that would overlap one, and a rear corner on an edge (which no range sensor
// sees) froze the robot. A command whose next footprint (one period ahead) would overlap the
// belief, while the present one does not, loses its turn, else its forward speed, whichever
// leaves it free and still moves; when neither does, the robot backs straight off.

#include "agent/diff_drive.hpp"
#include "agent/hal/motor_command.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {

WheelSpeeds GuardBody(const OccupancyGrid& belief, const Pose2& pose,
                      const TriangleShape& footprint, const DriveGeometry& geometry,
                      double period_s, const WheelSpeeds& wheels);

}  // namespace pe::agent
