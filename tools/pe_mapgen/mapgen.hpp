#pragma once
// Seeded map generator: an arena like the paper's Fig. 4 (many obstacles, traps, starts in the
// bottom corners out of each other's sight, the evader's goal top-left) or an open map.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::mapgen {

enum class Kind { kArena, kOpen };

struct Layout {
  int size_px = 600;
  double resolution_m = kMetresPerInch;  // one inch per pixel
  Pose2 pursuer_start{1.0, 1.0, kPi / 2};
  Pose2 evader_start{14.24, 1.0, kPi / 2};
  Vec2 goal{1.0, 14.24};
  TriangleShape robot;
  // Section VI: the robots "are likely to see each other in the center because the evader's goal
  // is in his opposing corner"; the evader's shortest path must come this close to the centre.
  double centre_radius_m = 60.0 * kMetresPerInch;  // 60 in
};

struct Generated {
  cv::Mat picture_bgr;
  std::uint64_t seed_used = 0;  // the seed whose drawing passed the checks
  int attempts = 0;
};

// Draws with `seed`, checks (goal reachable; for an arena also hidden starts and the centre), and
// re-draws with seed + 1, ... until the checks pass (at most `max_attempts`; throws
// std::runtime_error after that).
Generated Generate(Kind kind, std::uint64_t seed, const Layout& layout, int max_attempts = 100);

// The checks, also used by tests. Reachability: a path of the robot's centroid from each start to
// the goal over the map inflated by the robot's circumradius (12 in for the default triangle), a
// sufficient condition: a centroid path there can be driven with any heading. Sight: straight
// lines from each start's centroid to the centre, vertices and edge midpoints of the other's
// triangle all hit an obstacle (regardless of the vision range). Centre (the paper's premise): the
// evader's shortest centroid path to the goal over that same inflated map (8-connected, Euclidean
// step costs, no corner cutting) passes within layout.centre_radius_m of the map's centre.
bool GoalReachable(const cv::Mat& picture_bgr, const Layout& layout);
// GoalReachable's test for any map: per cell (row-major, grid.Index), 1 where a robot of
// circumradius radius_m reaches with its centroid from `from` (4-connected over the map
// inflated by radius_m); all 0 when `from` itself is blocked.
std::vector<std::uint8_t> CentroidReachable(const OccupancyGrid& grid, double radius_m,
                                            const Vec2& from);
bool StartsHidden(const cv::Mat& picture_bgr, const Layout& layout);
bool PassesCentre(const cv::Mat& picture_bgr, const Layout& layout);
// The closest distance (m) of that path's cell centres to the map's centre; infinity when the goal
// cannot be reached.
double CentreApproachM(const cv::Mat& picture_bgr, const Layout& layout);

// YAML for the picture (obstacles dark, obstacle_colours set).
std::string MapYaml(const std::string& image_file, const Layout& layout, Kind kind,
                    std::uint64_t seed);

}  // namespace pe::mapgen
