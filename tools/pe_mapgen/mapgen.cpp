#include "tools/pe_mapgen/mapgen.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/map_io.hpp"

namespace pe::mapgen {
namespace {

const cv::Scalar kInk(0, 0, 0);
constexpr int kDarkest = 0;
constexpr int kLightestObstacle = 100;  // obstacle_colours: [0, 0, 0] .. [100, 100, 100]

std::vector<ColourRange> ObstacleColours() {
  return {{cv::Vec3b(kDarkest, kDarkest, kDarkest),
           cv::Vec3b(kLightestObstacle, kLightestObstacle, kLightestObstacle)}};
}

OccupancyGrid Classify(const cv::Mat& pic, const Layout& layout) {
  return ClassifyPicture(pic, layout.resolution_m, Vec2::Zero(), ObstacleColours(), 0.65, false);
}

// World (m, y up) to picture pixel (column, row from the top).
cv::Point ToPixel(const Vec2& p, const Layout& l) {
  return {static_cast<int>(p.x() / l.resolution_m),
          l.size_px - 1 - static_cast<int>(p.y() / l.resolution_m)};
}

// Areas kept clear around the starts and the goal (pixels).
struct ClearZone {
  cv::Point centre;
  int radius;
};

class Drawer {
 public:
  Drawer(cv::Mat& pic, std::mt19937_64& rng, std::vector<ClearZone> zones)
      : pic_(pic), rng_(rng), zones_(std::move(zones)) {}

  int Uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double Real(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  bool Clear(const cv::Rect& box) const {
    for (const ClearZone& z : zones_) {
      const int cx = std::clamp(z.centre.x, box.x, box.x + box.width);
      const int cy = std::clamp(z.centre.y, box.y, box.y + box.height);
      const int dx = cx - z.centre.x;
      const int dy = cy - z.centre.y;
      if (dx * dx + dy * dy < z.radius * z.radius) return false;
    }
    return true;
  }

  // One random obstacle somewhere in the arena; returns false when it fell in a clear zone.
  bool RandomObstacle(int margin = 20) {
    const int n = pic_.cols;
    const cv::Point c(Uniform(margin, n - margin), Uniform(margin, n - margin));
    switch (Uniform(0, 5)) {
      case 0: {  // filled rectangle
        const cv::Rect r(c.x, c.y, Uniform(15, 70), Uniform(15, 70));
        if (!Clear(r)) return false;
        cv::rectangle(pic_, r, kInk, cv::FILLED);
        return true;
      }
      case 1: {  // filled disc
        const int rad = Uniform(8, 30);
        if (!Clear(cv::Rect(c.x - rad, c.y - rad, 2 * rad, 2 * rad))) return false;
        cv::circle(pic_, c, rad, kInk, cv::FILLED, cv::LINE_8);
        return true;
      }
      case 2:
      case 3: {  // filled or outline convex polygon (outline: one-pixel diagonal walls)
        std::vector<cv::Point> pts;
        const int k = Uniform(3, 6);
        const int rad = Uniform(18, 45);
        const double phase = Real(0, 2 * kPi);
        for (int i = 0; i < k; ++i) {
          const double a = phase + 2 * kPi * i / k + Real(-0.3, 0.3);
          const double rr = rad * Real(0.6, 1.0);
          pts.emplace_back(c.x + static_cast<int>(rr * std::cos(a)),
                           c.y + static_cast<int>(rr * std::sin(a)));
        }
        if (!Clear(cv::boundingRect(pts))) return false;
        if (Uniform(0, 1) == 0) {
          cv::fillConvexPoly(pic_, pts, kInk, cv::LINE_8);
        } else {
          cv::polylines(pic_, std::vector<std::vector<cv::Point>>{pts}, true, kInk, 1, cv::LINE_8);
        }
        return true;
      }
      case 4: {  // outline rectangle, one pixel thin
        const cv::Rect r(c.x, c.y, Uniform(25, 80), Uniform(25, 80));
        if (!Clear(r)) return false;
        cv::rectangle(pic_, r, kInk, 1, cv::LINE_8);
        return true;
      }
      default: {  // a one-pixel diagonal wall
        const double a = Real(0, kPi);
        const int len = Uniform(30, 90);
        const cv::Point d(static_cast<int>(len * std::cos(a)), static_cast<int>(len * std::sin(a)));
        const cv::Point p0 = c - d * 0.5;
        const cv::Point p1 = c + d * 0.5;
        if (!Clear(cv::boundingRect(std::vector<cv::Point>{p0, p1}))) return false;
        cv::line(pic_, p0, p1, kInk, 1, cv::LINE_8);
        return true;
      }
    }
  }

  // A U-shaped concavity: inner depth and width in pixels, walls `wall` thick, opening toward
  // `open_dir` (0 right, 1 up, 2 left, 3 down, in the picture).
  bool UTrap(cv::Point c, int depth, int width, int wall, int open_dir) {
    // Built opening right, then rotated by swapping axes.
    std::vector<cv::Rect> parts;
    const int w_out = width + 2 * wall;
    const int d_out = depth + wall;
    const auto rect = [&](int x, int y, int w, int h) {
      // (x, y) relative to the closed side's top-left, for opening right.
      switch (open_dir) {
        case 0:
          return cv::Rect(c.x + x, c.y + y, w, h);
        case 2:
          return cv::Rect(c.x + d_out - x - w, c.y + y, w, h);
        case 1:
          return cv::Rect(c.x + y, c.y + d_out - x - w, h, w);
        default:
          return cv::Rect(c.x + y, c.y + x, h, w);
      }
    };
    parts.push_back(rect(0, 0, wall, w_out));             // closed end
    parts.push_back(rect(0, 0, d_out, wall));             // one side
    parts.push_back(rect(0, w_out - wall, d_out, wall));  // other side
    for (const cv::Rect& r : parts) {
      if (!Clear(r)) return false;
    }
    for (const cv::Rect& r : parts) cv::rectangle(pic_, r, kInk, cv::FILLED);
    return true;
  }

  // Two blocks with a gap narrower than the robot's base between them.
  bool GapPair(cv::Point c, int gap, bool horizontal) {
    const cv::Rect a = horizontal ? cv::Rect(c.x, c.y, 40, 30) : cv::Rect(c.x, c.y, 30, 40);
    const cv::Rect b =
        horizontal ? cv::Rect(c.x + 40 + gap, c.y, 40, 30) : cv::Rect(c.x, c.y + 40 + gap, 30, 40);
    if (!Clear(a) || !Clear(b)) return false;
    cv::rectangle(pic_, a, kInk, cv::FILLED);
    cv::rectangle(pic_, b, kInk, cv::FILLED);
    return true;
  }

 private:
  cv::Mat& pic_;
  std::mt19937_64& rng_;
  std::vector<ClearZone> zones_;
};

cv::Mat Draw(Kind kind, std::uint64_t seed, const Layout& l) {
  std::mt19937_64 rng(seed);
  cv::Mat pic(l.size_px, l.size_px, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::rectangle(pic, cv::Rect(0, 0, l.size_px, l.size_px), kInk, 2);  // outer wall
  const int clear_start = 40;
  const int clear_goal = 36;
  Drawer d(pic, rng,
           {{ToPixel(l.pursuer_start.position(), l), clear_start},
            {ToPixel(l.evader_start.position(), l), clear_start},
            {ToPixel(l.goal, l), clear_goal}});
  const int n = l.size_px;
  if (kind == Kind::kOpen) {
    for (int placed = 0, tries = 0; placed < 5 && tries < 200; ++tries) {
      placed += d.RandomObstacle(150) ? 1 : 0;
    }
    return pic;
  }
  // A wall up from the bottom edge between the two starts: they must not see each other.
  const int wx = n / 2 + d.Uniform(-40, 40);
  cv::rectangle(pic, cv::Rect(wx, n - 150 - d.Uniform(0, 40), 10, 150 + 40), kInk, cv::FILLED);
  cv::rectangle(pic, cv::Rect(wx - 50, n - 150 - d.Uniform(0, 30), 60, 8), kInk, cv::FILLED);
  // Traps on the evader's likely way (bottom right to top left), opening toward it.
  // Depths and widths in pixels (= inches): deeper than the 18 in robot, wide enough to enter.
  d.UTrap({n / 2 + d.Uniform(0, 40), n / 2 + d.Uniform(-30, 30)}, d.Uniform(40, 60),
          d.Uniform(30, 44), 5, 0);
  d.UTrap({n / 3 + d.Uniform(-20, 20), n / 3 + d.Uniform(-20, 20)}, d.Uniform(30, 50),
          d.Uniform(28, 40), 4, 3);
  d.UTrap({2 * n / 3 + d.Uniform(0, 40), n / 4 + d.Uniform(-20, 20)}, d.Uniform(30, 50),
          d.Uniform(28, 40), 4, 3);
  d.UTrap({n / 6 + d.Uniform(-20, 20), 2 * n / 3 + d.Uniform(-20, 20)}, d.Uniform(30, 45),
          d.Uniform(28, 36), 3, 0);
  // Gaps narrower than the 12 in base.
  d.GapPair({n / 4 + d.Uniform(-20, 20), n / 2 + d.Uniform(-20, 20)}, d.Uniform(6, 10), true);
  d.GapPair({n / 2 + d.Uniform(-20, 20), n / 5 + d.Uniform(-10, 10)}, d.Uniform(6, 10), false);
  d.GapPair({3 * n / 4 + d.Uniform(-20, 20), 3 * n / 5 + d.Uniform(-20, 20)}, d.Uniform(6, 10),
            true);
  for (int placed = 0, tries = 0; placed < 40 && tries < 2000; ++tries) {
    placed += d.RandomObstacle() ? 1 : 0;
  }
  return pic;
}

// The true map with its obstacles (and the border) grown by the robot's circumradius: a centroid on
// a free cell keeps the whole footprint clear with any heading, so a centroid path here is a
// sufficient condition for a drivable one.
class InflatedMap {
 public:
  InflatedMap(const cv::Mat& pic, const Layout& l)
      : InflatedMap(Classify(pic, l), l.robot.circumradius_m()) {}
  InflatedMap(OccupancyGrid grid, double radius_m) : grid_(std::move(grid)) {
    const int w = grid_.width();
    const int h = grid_.height();
    cv::Mat1b occ(h, w, static_cast<unsigned char>(0));
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) occ(y, x) = grid_.At(x, y) == Cell::kOccupied ? 255 : 0;
    }
    r_ = static_cast<int>(std::ceil(radius_m / grid_.resolution_m()));
    cv::dilate(occ, inflated_,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * r_ + 1, 2 * r_ + 1)));
  }

  const OccupancyGrid& grid() const { return grid_; }

  // Cells within r of the border are blocked too (out of bounds counts as occupied).
  bool Blocked(int x, int y) const {
    return x < r_ || y < r_ || x >= grid_.width() - r_ || y >= grid_.height() - r_ ||
           inflated_(y, x) != 0;
  }

  // Per cell (row-major, grid.Index): 1 where the centroid can go from `from`, 4-connected.
  std::vector<std::uint8_t> Reachable(const Vec2& from) const {
    return FloodFill4(grid_, grid_.WorldToCell(from), [&](int x, int y) { return !Blocked(x, y); });
  }

  // Shortest centroid path (cells, from `from` to `to`; empty when there is none): 8-connected
  // Dijkstra with Euclidean step costs. A diagonal step needs both side cells free, so the path
  // never cuts an inflated corner and reaches exactly what a 4-connected search reaches.
  std::vector<CellIndex> ShortestPath(const Vec2& from, const Vec2& to) const {
    const CellIndex s = grid_.WorldToCell(from);
    const CellIndex g = grid_.WorldToCell(to);
    if (Blocked(s.x, s.y) || Blocked(g.x, g.y)) return {};
    const std::size_t n = grid_.cells().size();
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> parent(n, kNone);
    using Entry = std::pair<double, std::size_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    const std::size_t start = grid_.Index(s.x, s.y);
    const std::size_t goal = grid_.Index(g.x, g.y);
    dist[start] = 0.0;
    open.emplace(0.0, start);
    const auto cell = [w = static_cast<std::size_t>(grid_.width())](std::size_t i) {
      return CellIndex{static_cast<int>(i % w), static_cast<int>(i / w)};
    };
    while (!open.empty()) {
      const auto [d, i] = open.top();
      open.pop();
      if (i == goal) break;
      if (d > dist[i]) continue;  // a stale entry
      const auto [x, y] = cell(i);
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int nx = x + dx;
          const int ny = y + dy;
          if (!grid_.InBounds(nx, ny) || Blocked(nx, ny)) continue;
          if (dx != 0 && dy != 0 && (Blocked(x + dx, y) || Blocked(x, y + dy))) continue;
          const std::size_t j = grid_.Index(nx, ny);
          const double nd = d + (dx != 0 && dy != 0 ? std::numbers::sqrt2 : 1.0);
          if (nd >= dist[j]) continue;
          dist[j] = nd;
          parent[j] = i;
          open.emplace(nd, j);
        }
      }
    }
    if (parent[goal] == kNone && goal != start) return {};
    std::vector<CellIndex> path;
    for (std::size_t i = goal; i != kNone; i = parent[i]) path.push_back(cell(i));
    std::reverse(path.begin(), path.end());
    return path;
  }

 private:
  OccupancyGrid grid_;
  cv::Mat1b inflated_;
  int r_ = 0;
};

}  // namespace

std::vector<std::uint8_t> CentroidReachable(const OccupancyGrid& grid, double radius_m,
                                            const Vec2& from) {
  return InflatedMap(grid, radius_m).Reachable(from);
}

bool GoalReachable(const cv::Mat& pic, const Layout& l) {
  const InflatedMap map(pic, l);
  return !map.ShortestPath(l.evader_start.position(), l.goal).empty() &&
         !map.ShortestPath(l.pursuer_start.position(), l.goal).empty();
}

double CentreApproachM(const cv::Mat& pic, const Layout& l) {
  const InflatedMap map(pic, l);
  const OccupancyGrid& grid = map.grid();
  const Vec2 centre = grid.origin() + 0.5 * Vec2(grid.width_m(), grid.height_m());
  double closest_m = std::numeric_limits<double>::infinity();
  for (const CellIndex& c : map.ShortestPath(l.evader_start.position(), l.goal)) {
    closest_m = std::min(closest_m, (grid.CellCenter(c) - centre).norm());
  }
  return closest_m;
}

bool PassesCentre(const cv::Mat& pic, const Layout& l) {
  return CentreApproachM(pic, l) <= l.centre_radius_m;
}

bool StartsHidden(const cv::Mat& pic, const Layout& l) {
  const OccupancyGrid grid = Classify(pic, l);
  const auto hidden = [&](const Pose2& eye, const Pose2& other) {
    const Triangle t = TriangleVertices(other, l.robot);
    const Vec2 targets[7] = {
        other.position(),   t[0], t[1], t[2], 0.5 * (t[0] + t[1]), 0.5 * (t[1] + t[2]),
        0.5 * (t[2] + t[0])};
    for (const Vec2& p : targets) {
      const Vec2 v = p - eye.position();
      const double dist = v.norm();
      if (CastRay(grid, eye.position(), v / dist, dist) >= dist) return false;
    }
    return true;
  };
  return hidden(l.pursuer_start, l.evader_start) && hidden(l.evader_start, l.pursuer_start);
}

Generated Generate(Kind kind, std::uint64_t seed, const Layout& layout, int max_attempts) {
  for (int a = 0; a < max_attempts; ++a) {
    const std::uint64_t s = seed + static_cast<std::uint64_t>(a);
    cv::Mat pic = Draw(kind, s, layout);
    if (!GoalReachable(pic, layout)) continue;
    if (kind == Kind::kArena && !StartsHidden(pic, layout)) continue;
    if (kind == Kind::kArena && !PassesCentre(pic, layout)) continue;
    return {pic, s, a + 1};
  }
  throw std::runtime_error("no map passed the checks in " + std::to_string(max_attempts) +
                           " attempts from seed " + std::to_string(seed));
}

std::string MapYaml(const std::string& image_file, const Layout& l, Kind kind, std::uint64_t seed) {
  std::ostringstream y;
  y << "# Generated by pe_mapgen --kind " << (kind == Kind::kArena ? "arena" : "open") << " --seed "
    << seed << " (the seed that passed the checks).\n"
    << "# " << l.size_px << "x" << l.size_px
    << " pixels at one inch per pixel; ROS map_server convention, origin lower left.\n"
    << "# Layout: pursuer start (" << l.pursuer_start.x << ", " << l.pursuer_start.y
    << ") m, evader start (" << l.evader_start.x << ", " << l.evader_start.y << ") m, goal ("
    << l.goal.x() << ", " << l.goal.y() << ") m.\n"
    << "image: " << image_file << "\n"
    << "resolution: " << l.resolution_m << "\n"
    << "origin: [0.0, 0.0, 0.0]\n"
    << "negate: 0\n"
    << "occupied_thresh: 0.65\n"
    << "free_thresh: 0.196\n"
    << "obstacle_colours:\n"
    << "  - {min_rgb: [" << kDarkest << ", " << kDarkest << ", " << kDarkest << "], max_rgb: ["
    << kLightestObstacle << ", " << kLightestObstacle << ", " << kLightestObstacle << "]}\n";
  return y.str();
}

}  // namespace pe::mapgen
