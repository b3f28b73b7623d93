#pragma once
// Loading a map: a picture plus a YAML file in the ROS map_server convention (image, resolution,
// origin, occupied_thresh, free_thresh, negate), extended with `obstacle_colours`, a list of
// {min_rgb: [r, g, b], max_rgb: [r, g, b]} ranges. When the list is present a pixel is an obstacle
// iff its colour lies in one of the ranges; otherwise the ROS rule applies: p = (255 - grey) / 255
// (or grey / 255 when negate is set) and p > occupied_thresh means obstacle. Everything else is
// free (the simulator's true map has no unknown cells).
//
// Outline pictures (one-pixel walls, diagonals, anti-aliased or JPEG-noisy edges) must still block
// robots and rays, so after classification two repairs run on the obstacle mask:
//  - diagonal sealing: two obstacle pixels that touch only at a corner get one of the two shared
//    neighbours filled, so every 8-connected wall is also 4-connected;
//  - pinhole closing: a free pixel with obstacles on both sides (left and right, or above and
//    below) becomes an obstacle, so a dropped pixel in a noisy line does not open a gap.
// Neither changes anything a 12-inch robot could pass, and both only add obstacle pixels.
//
// Library pe_mapio (links OpenCV); the agent never needs it.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/grid.hpp"

namespace pe {

struct ColourRange {
  cv::Vec3b min_rgb;
  cv::Vec3b max_rgb;
};

struct MapData {
  OccupancyGrid grid;           // kFree / kOccupied; grid row 0 is the picture's BOTTOM row
  cv::Mat picture_bgr;          // the picture as loaded (CV_8UC3, row 0 at the top)
  std::string yaml_path;        // as given
  std::string image_path;       // resolved against the YAML file's folder
  std::string image_sha256;     // lower-case hex SHA-256 of the picture file's bytes
  double origin_yaw_rad = 0.0;  // read for completeness; the simulator requires 0
  std::vector<ColourRange> obstacle_colours;  // empty: the grey-threshold rule was used
  // Pixels the picture marks (partly) transparent; their stored colour is what counts, as in
  // cv::imread, which may not be what the picture looks like over a background.
  long long transparent_pixels = 0;
};

// Loads and classifies a map. Throws InputError naming the file and field on any problem
// (missing YAML, missing or unreadable picture, missing or wrong-typed field).
MapData LoadMap(const std::string& yaml_path);

// Classifies a BGR picture into a grid with the rules above (exposed for tests and the generator).
// `ranges` empty: grey-threshold rule with `occupied_thresh` and `negate`.
OccupancyGrid ClassifyPicture(const cv::Mat& picture_bgr, double resolution_m, const Vec2& origin,
                              const std::vector<ColourRange>& ranges, double occupied_thresh,
                              bool negate);

// Lower-case hex SHA-256 of a file's bytes; throws InputError when it cannot be read.
std::string Sha256OfFile(const std::string& path);

}  // namespace pe
