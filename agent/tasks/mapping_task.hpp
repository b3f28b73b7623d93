#pragma once
// Mapping: the agent's own occupancy grid from the vision rays (TraverseRay). Cells a ray passes
// through become free unless already known occupied (obstacles do not move; this keeps a cell
// clipped by a ray's corner from being erased); the cell a ray stops in becomes occupied, but
// only for obstacle hits: robots are not obstacles. Unknown counts as free for planning.

#include "agent/hal/sensor_frame.hpp"
#include "agent/state.hpp"
#include "agent/task.hpp"
#include "common/grid.hpp"

namespace pe::agent {

// Marks one frame's rays into `grid`; appends the cells that became occupied to newly_occupied.
void IntegrateRays(const SensorFrame& frame, OccupancyGrid& grid,
                   std::vector<CellIndex>* newly_occupied = nullptr);

class MappingTask : public Task {
 public:
  std::string Name() const override { return "mapping"; }
  void Run(AgentState& state) override {
    IntegrateRays(state.frame, state.belief, &state.occupied_log);
  }
};

}  // namespace pe::agent
