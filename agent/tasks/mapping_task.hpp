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

#include <cstdint>
#include <optional>
#include <vector>

namespace pe::agent {

// How many cells of each 8 x 8 block of a belief grid are still unknown, so that a ray can pass a
// block with nothing left to mark in one leap instead of cell by cell (after the first seconds,
// most of a 240 in ray runs through known space). Kept by the functions below as they mark cells;
// whoever else writes the grid must Reset it.
class UnknownBlocks {
 public:
  static constexpr int kShift = 3;
  static constexpr int kCells = 1 << kShift;

  // Counts afresh from `grid`.
  void Reset(const OccupancyGrid& grid);
  // True when Reset was given a grid of this geometry.
  bool Matches(const OccupancyGrid& grid) const {
    return grid.width() == width_ && grid.height() == height_;
  }
  // True when block (bx, by) lies wholly on the map and holds no unknown cell.
  bool AllKnown(int bx, int by) const {
    return bx >= 0 && by >= 0 && bx < blocks_x_ && by < blocks_y_ &&
           unknown_[static_cast<std::size_t>(by) * blocks_x_ + bx] == 0;
  }
  // Cell (ix, iy), on the map, was unknown and is now known.
  void MarkKnown(int ix, int iy) {
    --unknown_[static_cast<std::size_t>(iy >> kShift) * blocks_x_ + (ix >> kShift)];
  }

 private:
  int width_ = -1, height_ = -1;
  int blocks_x_ = 0, blocks_y_ = 0;
  // Per block: unknown cells, plus the cells off the map (a border block never counts as known).
  std::vector<std::uint8_t> unknown_;
};

// Marks one frame's rays into `grid`; appends the cells that became occupied to newly_occupied.
// With `unknown` (matching the grid), rays leap over blocks with nothing left to mark: the grid
// ends up the same.
void IntegrateRays(const SensorFrame& frame, OccupancyGrid& grid,
                   std::vector<CellIndex>* newly_occupied = nullptr,
                   UnknownBlocks* unknown = nullptr);

// Marks the range sensors' hits; `other` is where the robot seen in this frame is, if any.
void IntegrateRanges(const SensorFrame& frame, const TriangleShape& shape,
                     const std::optional<Vec2>& other, OccupancyGrid& grid,
                     std::vector<CellIndex>* newly_occupied = nullptr,
                     UnknownBlocks* unknown = nullptr);

class MappingTask : public Task {
 public:
  explicit MappingTask(const TriangleShape& shape) : shape_(shape) {}
  std::string Name() const override { return "mapping"; }
  void Run(AgentState& state) override;

 private:
  TriangleShape shape_;
  UnknownBlocks unknown_;  // of state.belief, which only this task writes
};

}  // namespace pe::agent
