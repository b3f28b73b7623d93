#pragma once
// Mapping: the agent's own occupancy grid from the vision rays (CellWalk). Cells a ray passes
// through become free unless already known occupied (obstacles do not move; this keeps a cell
// clipped by a ray's corner from being erased); the cell a ray stops in becomes occupied, but
// only for obstacle hits: robots are not obstacles. Unknown counts as free for planning.
// The three range sensors at the apex mark the cell they hit too: they are what Algorithm 2
// reacts to, and a thin wall that the vision rays slipped past must also stop the planner, or it
// keeps sending the robot into what the reactive layer will not let it enter. A range hit next to
// the robot seen in this frame is left out (range sensors do not tell robots from walls).

#include "agent/hal/sensor_frame.hpp"
#include "agent/state.hpp"
#include "agent/task.hpp"
#include "common/grid.hpp"

#include <optional>

namespace pe::agent {

// Marks one frame's rays into `grid`; appends the cells that became occupied to newly_occupied.
void IntegrateRays(const SensorFrame& frame, OccupancyGrid& grid,
                   std::vector<CellIndex>* newly_occupied = nullptr);

// Two neighbouring vision rays that both hit obstacles less than max_gap_m apart (the robot's base
// width) saw one surface, or two with a gap the robot cannot pass: the cells between the hit
// points become occupied. Rays are 2 degrees apart, so a thin wall seen from afar or at a glancing
// angle was marked as dots with holes between them, the planner sent the robot through the holes,
// and every map update, as the wall filled in, made the path collide again at its mouth.
void CloseNarrowGaps(const SensorFrame& frame, double max_gap_m, OccupancyGrid& grid,
                     std::vector<CellIndex>* newly_occupied = nullptr);

// Marks the range sensors' hits; `other` is where the robot seen in this frame is, if any.
void IntegrateRanges(const SensorFrame& frame, const TriangleShape& shape,
                     const std::optional<Vec2>& other, OccupancyGrid& grid,
                     std::vector<CellIndex>* newly_occupied = nullptr);

class MappingTask : public Task {
 public:
  explicit MappingTask(const TriangleShape& shape) : shape_(shape) {}
  std::string Name() const override { return "mapping"; }
  void Run(AgentState& state) override;

 private:
  TriangleShape shape_;
};

}  // namespace pe::agent
