#include "common/map_io.hpp"

#include <glib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgproc.hpp>

#include "common/input_error.hpp"
#include "common/picture_io.hpp"
#include "common/yaml_fields.hpp"

namespace pe {
namespace {

cv::Vec3b ReadRgb(const YamlView& view, const std::string& key) {
  if (!view.Has(key)) view.Fail(key, "missing required field");
  const YAML::Node n = view.Raw(key);
  if (!n.IsSequence() || n.size() != 3)
    view.Fail(key, "expected a list of three numbers [r, g, b]");
  cv::Vec3b rgb;
  for (std::size_t i = 0; i < 3; ++i) {
    int v = 0;
    try {
      v = n[i].as<int>();
    } catch (const YAML::Exception&) {
      view.Fail(key, "expected integers 0..255, got '" + n[i].Scalar() + "'");
    }
    if (v < 0 || v > 255) view.Fail(key, "value " + std::to_string(v) + " is outside [0, 255]");
    rgb[static_cast<int>(i)] = static_cast<unsigned char>(v);
  }
  return rgb;
}

bool InRange(const cv::Vec3b& bgr, const ColourRange& r) {
  // Picture is BGR, ranges are RGB.
  for (int c = 0; c < 3; ++c) {
    const unsigned char v = bgr[2 - c];
    if (v < r.min_rgb[c] || v > r.max_rgb[c]) return false;
  }
  return true;
}

// The two repairs documented in map_io.hpp, on a mask in picture coordinates (1 = obstacle).
void RepairMask(cv::Mat1b& mask) {
  const int w = mask.cols;
  const int h = mask.rows;
  const auto at = [&](int x, int y) -> bool {
    return x >= 0 && y >= 0 && x < w && y < h && mask(y, x) != 0;
  };
  // Pinholes first, then diagonal sealing (which works on the result).
  cv::Mat1b closed = mask.clone();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (mask(y, x)) continue;
      if ((at(x - 1, y) && at(x + 1, y)) || (at(x, y - 1) && at(x, y + 1))) closed(y, x) = 1;
    }
  }
  mask = closed;
  for (int y = 0; y + 1 < h; ++y) {
    for (int x = 0; x + 1 < w; ++x) {
      const bool a = mask(y, x), b = mask(y, x + 1), c = mask(y + 1, x), d = mask(y + 1, x + 1);
      if (a && d && !b && !c) mask(y, x + 1) = 1;
      if (b && c && !a && !d) mask(y, x) = 1;
    }
  }
}

}  // namespace

OccupancyGrid ClassifyPicture(const cv::Mat& picture_bgr, double resolution_m, const Vec2& origin,
                              const std::vector<ColourRange>& ranges, double occupied_thresh,
                              bool negate) {
  const int w = picture_bgr.cols;
  const int h = picture_bgr.rows;
  cv::Mat1b mask(h, w, static_cast<unsigned char>(0));
  cv::Mat grey;
  if (ranges.empty()) cv::cvtColor(picture_bgr, grey, cv::COLOR_BGR2GRAY);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bool obstacle = false;
      if (ranges.empty()) {
        const double g = grey.at<unsigned char>(y, x);
        const double p = negate ? g / 255.0 : (255.0 - g) / 255.0;
        obstacle = p > occupied_thresh;
      } else {
        const cv::Vec3b bgr = picture_bgr.at<cv::Vec3b>(y, x);
        for (const ColourRange& r : ranges) {
          if (InRange(bgr, r)) {
            obstacle = true;
            break;
          }
        }
      }
      mask(y, x) = obstacle ? 1 : 0;
    }
  }
  RepairMask(mask);
  OccupancyGrid grid(w, h, resolution_m, origin, Cell::kFree);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (mask(y, x)) grid.Set(x, h - 1 - y, Cell::kOccupied);  // picture row 0 is the top
    }
  }
  return grid;
}

std::string Sha256OfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  gchar* hex = g_compute_checksum_for_data(
      G_CHECKSUM_SHA256, reinterpret_cast<const guchar*>(bytes.data()), bytes.size());
  std::string out(hex);
  g_free(hex);
  return out;
}

MapData LoadMap(const std::string& yaml_path) {
  const YamlView y = YamlView::LoadFile(yaml_path);
  MapData map;
  map.yaml_path = yaml_path;
  const std::string image = y.String("image");
  if (image.empty()) y.Fail("image", "must name a picture file");
  std::filesystem::path image_path(image);
  if (image_path.is_relative()) image_path = std::filesystem::path(yaml_path).parent_path() / image;
  map.image_path = image_path.lexically_normal().string();
  const double resolution_m = y.Double("resolution", 1e-4, 100.0);
  if (!y.Has("origin")) y.Fail("origin", "missing required field");
  const YAML::Node o = y.Raw("origin");
  if (!o.IsSequence() || o.size() != 3) y.Fail("origin", "expected [x, y, yaw]");
  double origin[3] = {0, 0, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      origin[i] = o[i].as<double>();
    } catch (const YAML::Exception&) {
      y.Fail("origin", "expected numbers, got '" + o[i].Scalar() + "'");
    }
    if (!std::isfinite(origin[i])) y.Fail("origin", "must be finite");
  }
  if (origin[2] != 0.0) y.Fail("origin", "a rotated map (yaw != 0) is not supported");
  map.origin_yaw_rad = origin[2];
  const double occupied_thresh = y.Double("occupied_thresh", 0.0, 1.0, 0.65);
  const double free_thresh = y.Double("free_thresh", 0.0, 1.0, 0.196);
  if (free_thresh > occupied_thresh) y.Fail("free_thresh", "must not exceed occupied_thresh");
  bool negate = false;
  if (y.Has("negate")) {
    // map_server writes 0/1; accept those as well as true/false.
    const YAML::Node n = y.Raw("negate");
    if (n.IsScalar() && (n.Scalar() == "0" || n.Scalar() == "1")) {
      negate = n.Scalar() == "1";
    } else {
      negate = y.Bool("negate");
    }
  }
  if (y.Has("obstacle_colours")) {
    const YamlView list = y.Child("obstacle_colours");
    if (!list.IsSequence() || list.Size() == 0) {
      y.Fail("obstacle_colours", "expected a non-empty list of {min_rgb, max_rgb}");
    }
    for (std::size_t i = 0; i < list.Size(); ++i) {
      const YamlView e = list.Element(i);
      if (!e.IsMap()) e.Fail("", "expected {min_rgb: [r, g, b], max_rgb: [r, g, b]}");
      ColourRange r{ReadRgb(e, "min_rgb"), ReadRgb(e, "max_rgb")};
      for (int c = 0; c < 3; ++c) {
        if (r.min_rgb[c] > r.max_rgb[c]) e.Fail("min_rgb", "exceeds max_rgb");
      }
      map.obstacle_colours.push_back(r);
    }
  }
  // map_server's `mode`: trinary (the default) and scale both classify by occupied_thresh here
  // (free and unknown are one class in a world picture); raw values are not occupancy.
  const std::string mode = y.String("mode", "trinary");
  if (mode == "raw") {
    y.Fail("mode", "'raw' (pixel values as occupancy) is not supported; use trinary or scale");
  } else if (mode != "trinary" && mode != "scale") {
    y.Fail("mode", "expected 'trinary', 'scale' or 'raw', got '" + mode + "'");
  }
  y.RejectUnknownKeys();
  if (!std::filesystem::exists(map.image_path)) {
    throw InputError(y.Where("image") + ": picture '" + map.image_path + "' not found");
  }
  std::string why;
  PictureInfo picture_info;
  if (!ReadPictureBgr(map.image_path, &map.picture_bgr, &why, &picture_info)) {
    throw InputError(y.Where("image") + ": cannot decode picture '" + map.image_path + "': " + why);
  }
  map.transparent_pixels = picture_info.transparent_pixels;
  map.image_sha256 = Sha256OfFile(map.image_path);
  map.grid = ClassifyPicture(map.picture_bgr, resolution_m, Vec2(origin[0], origin[1]),
                             map.obstacle_colours, occupied_thresh, negate);
  return map;
}

}  // namespace pe
