#include "common/rle.hpp"

namespace pe {

CellRuns EncodeRuns(const OccupancyGrid& grid) {
  CellRuns runs;
  const auto& cells = grid.cells();
  std::size_t i = 0;
  while (i < cells.size()) {
    std::size_t j = i + 1;
    while (j < cells.size() && cells[j] == cells[i]) ++j;
    runs.lengths.push_back(static_cast<std::int32_t>(j - i));
    runs.values.push_back(static_cast<std::int8_t>(cells[i]));
    i = j;
  }
  return runs;
}

bool DecodeRuns(const CellRuns& runs, OccupancyGrid& grid) {
  if (runs.lengths.size() != runs.values.size()) return false;
  const std::size_t total = static_cast<std::size_t>(grid.width()) * grid.height();
  std::size_t pos = 0;
  for (std::size_t r = 0; r < runs.lengths.size(); ++r) {
    const std::int32_t len = runs.lengths[r];
    const std::int8_t v = runs.values[r];
    if (len <= 0 || v < 0 || v > 2 || pos + static_cast<std::size_t>(len) > total) return false;
    for (std::int32_t k = 0; k < len; ++k, ++pos) {
      grid.Set(static_cast<int>(pos % grid.width()), static_cast<int>(pos / grid.width()),
               static_cast<Cell>(v));
    }
  }
  return pos == total;
}

}  // namespace pe
