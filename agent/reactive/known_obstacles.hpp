#pragma once
// Which range readings the map already explains. Vision maps everything the range sensors can
// reach (240 in against 18 in), so while the robot follows a path the planner found feasible on
// that map, a reading off a known obstacle says nothing the path did not allow for; Algorithm 2
// turning the robot away from it made passages the path threads (a gap a little wider than the
// robot) impassable, the robot turning to and fro at their mouth. Readings off obstacles the map
// does not hold (thin ones the vision rays slipped past, a robot) keep Algorithm 2 in charge.

#include <array>

#include "agent/hal/sensor_frame.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::agent {

// The readings with those whose hit point lies on (or next to) a known obstacle cell turned into
// "nothing seen" (distance = max). The sensors sit at the apex.
std::array<RangeReading, 3> UnexplainedReadings(const std::array<RangeReading, 3>& ranges,
                                                const Pose2& pose, const TriangleShape& footprint,
                                                const OccupancyGrid& belief);

}  // namespace pe::agent
