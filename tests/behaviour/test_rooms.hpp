#pragma once
// Belief maps for behaviour tests: a room of w x h one-inch cells walled round its edge.

#include "common/grid.hpp"

namespace pe::behaviour::test_rooms {

inline OccupancyGrid WalledRoom(int w, int h, Cell fill) {
  OccupancyGrid g(w, h, kMetresPerInch, Vec2::Zero(), fill);
  for (int x = 0; x < w; ++x) {
    g.Set(x, 0, Cell::kOccupied);
    g.Set(x, h - 1, Cell::kOccupied);
  }
  for (int y = 0; y < h; ++y) {
    g.Set(0, y, Cell::kOccupied);
    g.Set(w - 1, y, Cell::kOccupied);
  }
  return g;
}

}  // namespace pe::behaviour::test_rooms
