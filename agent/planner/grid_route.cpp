#include "agent/planner/grid_route.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

namespace pe::planner {
namespace {

// A cell whose clearance is below the apex radius (no room to turn in place) costs up to this
// much more per step, so that the route keeps to the middle of passages.
constexpr double kTightCost = 2.0;
// Knots are looked for at most this many route cells ahead (bounds the taut pull's work).
constexpr int kMaxLookahead = 400;
constexpr int kMaxStartLookahead = 120;  // from the robot, where the exact start check runs

}  // namespace

bool GridRoute::Passable(int ix, int iy) const {
  if (!map_->InBounds(ix, iy)) return false;
  if (!map_->BandBlocked(ix, iy)) return true;
  if (ix < free_lo_.x || iy < free_lo_.y || ix > free_hi_.x || iy > free_hi_.y) return false;
  if ((map_->CellCentre(ix, iy) - free_centre_).norm() > free_radius_m_) return false;
  return map_->CentreClearance(ix, iy) > half_base_m_;
}

std::optional<std::vector<Vec2>> GridRoute::Find(const Pose2& start, const Vec2& goal,
                                                 int max_knots, double free_radius_m) {
  const int w = map_->width(), h = map_->height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (g_.size() != n) {
    g_.assign(n, 0.0f);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    search_ = 0;
  }
  // Stamps 2k+1 (open or closed, g valid) and 2k+2 (closed) belong to search k.
  search_ += 2;
  if (search_ >= 0xfffffff0u) {
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    search_ = 2;
  }
  const std::uint32_t seen = search_ - 1, closed = search_;
  free_centre_ = start.position();
  free_radius_m_ = free_radius_m;
  const Vec2 reach(free_radius_m, free_radius_m);
  free_lo_ = map_->WorldToCell(free_centre_ - reach);
  free_hi_ = map_->WorldToCell(free_centre_ + reach);
  const CellIndex s = map_->WorldToCell(start.position());
  const CellIndex t = map_->WorldToCell(goal);
  // The start cell is where the robot stands: passable whatever the map says of it.
  if (!map_->InBounds(s.x, s.y)) return std::nullopt;
  // The goal's own cell may lie in the band (a goal next to a wall): it needs the bare robot only.
  if (!map_->InBounds(t.x, t.y) ||
      (!Passable(t.x, t.y) && !(map_->CentreClearance(t.x, t.y) > half_base_m_))) {
    return std::nullopt;
  }
  const auto idx = [w](int x, int y) {
    return static_cast<std::int32_t>(y) * w + static_cast<std::int32_t>(x);
  };
  const auto heuristic = [&](int x, int y) {
    const double dx = std::abs(x - t.x), dy = std::abs(y - t.y);
    return static_cast<float>(std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  const double outer = checker_->radii().outer_m;
  const auto step_cost = [&](int x, int y) {
    const double deficit = std::max(0.0, outer - map_->CentreClearance(x, y)) / outer;
    return 1.0 + kTightCost * deficit;
  };
  using Entry = std::pair<float, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::int32_t si = idx(s.x, s.y), ti = idx(t.x, t.y);
  g_[si] = 0.0f;
  parent_[si] = -1;
  stamp_[si] = seen;
  open.push({heuristic(s.x, s.y), si});
  bool found = false;
  while (!open.empty()) {
    const std::int32_t ci = open.top().second;
    open.pop();
    if (stamp_[ci] == closed) continue;
    stamp_[ci] = closed;
    ++expanded_;
    if (ci == ti) {
      found = true;
      break;
    }
    const int cx = ci % w, cy = ci / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        const bool is_goal = nx == t.x && ny == t.y;
        if (!is_goal && !Passable(nx, ny)) continue;
        if (!map_->InBounds(nx, ny)) continue;
        // No corner cutting: a diagonal step needs both side cells passable.
        if (dx != 0 && dy != 0 && (!Passable(cx + dx, cy) || !Passable(cx, cy + dy))) continue;
        const std::int32_t ni = idx(nx, ny);
        if (stamp_[ni] == closed) continue;
        const float g = g_[ci] + static_cast<float>((dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0) *
                                                    step_cost(nx, ny));
        if (stamp_[ni] == seen && g >= g_[ni]) continue;
        g_[ni] = g;
        parent_[ni] = ci;
        stamp_[ni] = seen;
        open.push({g + heuristic(nx, ny), ni});
      }
    }
  }
  if (!found) return std::nullopt;
  std::vector<int> cells;
  for (std::int32_t c = ti; c >= 0; c = parent_[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  return PullTaut(cells, start, goal, max_knots);
}

std::vector<Vec2> GridRoute::PullTaut(const std::vector<int>& cells, const Pose2& start,
                                      const Vec2& goal, int max_knots) const {
  const int w = map_->width();
  const int m = static_cast<int>(cells.size()) - 1;
  const auto point = [&](int k) {
    if (k == 0) return start.position();
    if (k == m) return goal;
    return map_->CellCentre(cells[k] % w, cells[k] / w);
  };
  const double outer = checker_->radii().outer_m;
  std::vector<Vec2> knots{start.position()};
  int i = 0;
  while (i < m) {
    const Vec2 a = knots.back();
    // The furthest cell in sight with room to turn there; failing that, the one in sight with
    // the most room.
    int roomy = -1, widest = -1;
    double widest_clearance = -1.0;
    const int limit = std::min(m, i + (i == 0 ? kMaxStartLookahead : kMaxLookahead));
    for (int j = i + 1; j <= limit; ++j) {
      const Vec2 b = point(j);
      const Vec2 d = b - a;
      FootprintChecker::Hits hits = checker_->SegmentCollisions(a, b);
      if (i == 0) hits = start_->SegmentHits(a, b, std::atan2(d.y(), d.x()), hits);
      if (hits.runs > 0) break;
      const double c = j == m ? outer : map_->ClearanceLowerBound(b);
      if (c >= outer) roomy = j;
      if (c > widest_clearance) {
        widest_clearance = c;
        widest = j;
      }
    }
    const int next = roomy >= 0 ? roomy : (widest >= 0 ? widest : i + 1);
    knots.push_back(point(next));
    i = next;
  }
  if (static_cast<int>(knots.size()) > max_knots) {
    knots.resize(static_cast<std::size_t>(max_knots));
    knots.back() = goal;
  }
  return knots;
}

}  // namespace pe::planner
