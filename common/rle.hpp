#pragma once
// Run-length coding of an occupancy grid's cells, for the belief-map snapshot message: a 600x600
// belief map of a few hundred obstacles encodes to a few kB.

#include <cstdint>
#include <vector>

#include "common/grid.hpp"

namespace pe {

struct CellRuns {
  std::vector<std::int32_t> lengths;
  std::vector<std::int8_t> values;
};

CellRuns EncodeRuns(const OccupancyGrid& grid);

// Fills `grid` (already sized) from runs; returns false when the runs do not cover it exactly or
// hold a value that is not a cell state.
bool DecodeRuns(const CellRuns& runs, OccupancyGrid& grid);

}  // namespace pe
