#pragma once
// The cells of a belief_map_t (BELIEF_<ID>): one byte a cell, deflated with zlib. The agent's
// driver writes it; pe_view and the tests read it. Version 1 of the message carried a run-length
// code of 7-68 kB on the arena, above LCM's 64 kB fragment size; deflated, the same maps take
// 2-12 kB (lcmtypes/README.md, "Limits").

#include <pe/belief_map_t.hpp>

#include <optional>

#include "common/grid.hpp"

namespace pe {

// A belief message of `grid` (every field but nonce, utime and robot_id).
pe::belief_map_t EncodeBelief(const OccupancyGrid& grid);

// The grid a belief message carries, or nullopt when its geometry is invalid or its bytes are
// not one zlib stream of exactly width * height cell states.
std::optional<OccupancyGrid> DecodeBelief(const pe::belief_map_t& msg);

}  // namespace pe
