#pragma once
// The exact Euclidean distance transform of Felzenszwalb & Huttenlocher ("Distance transforms of
// sampled functions", 2012): two passes of a 1-D lower envelope of parabolas, linear in the cells.

#include <cstdint>
#include <span>
#include <vector>

namespace pe {

// For a width x height grid (row-major, row y at y * width) whose cells with site[i] != 0 are
// sites, returns the distance in cells from each cell's centre to the nearest site's centre
// (0 at a site, +infinity when there is no site at all).
std::vector<float> DistanceToSites(std::span<const std::uint8_t> site, int width, int height);

}  // namespace pe
