#include "tools/pe_bench_paths/reference_paths.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace pe::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool Free(const ClearanceMap& map, int x, int y) { return !map.BandBlocked(x, y); }

}  // namespace

std::optional<ReferencePath> AStar8(const ClearanceMap& map, const CellIndex& start,
                                    const CellIndex& goal) {
  const int w = map.width(), h = map.height();
  if (!Free(map, start.x, start.y) || !Free(map, goal.x, goal.y)) return std::nullopt;
  const auto idx = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  std::vector<double> g(static_cast<std::size_t>(w) * h, kInf);
  std::vector<int> parent(g.size(), -1);
  std::vector<char> closed(g.size(), 0);
  const auto heur = [&](int x, int y) {
    // Octile distance: admissible and consistent for 8-connected unit/sqrt2 steps.
    const int dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
    return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
  };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[idx(start.x, start.y)] = 0.0;
  open.push({heur(start.x, start.y), static_cast<int>(idx(start.x, start.y))});
  int expanded = 0;
  while (!open.empty()) {
    const int u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    ++expanded;
    const int ux = u % w, uy = u / w;
    if (ux == goal.x && uy == goal.y) break;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int vx = ux + dx, vy = uy + dy;
        if (!Free(map, vx, vy)) continue;
        if (dx != 0 && dy != 0 && (!Free(map, ux + dx, uy) || !Free(map, ux, uy + dy))) continue;
        const int v = static_cast<int>(idx(vx, vy));
        const double ng = g[u] + (dx != 0 && dy != 0 ? std::sqrt(2.0) : 1.0);
        if (ng < g[v]) {
          g[v] = ng;
          parent[v] = u;
          open.push({ng + heur(vx, vy), v});
        }
      }
    }
  }
  const int gi = static_cast<int>(idx(goal.x, goal.y));
  if (!std::isfinite(g[gi])) return std::nullopt;
  ReferencePath path;
  path.length_m = g[gi] * map.resolution_m();
  path.vertices = expanded;
  for (int v = gi; v >= 0; v = parent[v]) path.points.push_back(map.CellCentre(v % w, v / w));
  std::reverse(path.points.begin(), path.points.end());
  return path;
}

std::optional<ReferencePath> VisibilityGraphShortest(const ClearanceMap& map,
                                                     const FootprintChecker& checker,
                                                     const CellIndex& start,
                                                     const CellIndex& goal) {
  if (!Free(map, start.x, start.y) || !Free(map, goal.x, goal.y)) return std::nullopt;
  // Shortest paths between cell centres bend only at convex corners of the blocked region: free
  // cells with a blocked diagonal neighbour whose two shared side neighbours are free.
  std::vector<Vec2> v = {map.CellCentre(start.x, start.y), map.CellCentre(goal.x, goal.y)};
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!Free(map, x, y)) continue;
      bool corner = false;
      for (int dy = -1; dy <= 1 && !corner; dy += 2) {
        for (int dx = -1; dx <= 1 && !corner; dx += 2) {
          corner = !Free(map, x + dx, y + dy) && Free(map, x + dx, y) && Free(map, x, y + dy);
        }
      }
      if (corner) v.push_back(map.CellCentre(x, y));
    }
  }
  const int n = static_cast<int>(v.size());
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<char> closed(n, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[0] = 0.0;
  open.push({(v[1] - v[0]).norm(), 0});
  while (!open.empty()) {
    const int u = open.top().second;
    open.pop();
    if (closed[u]) continue;
    closed[u] = 1;
    if (u == 1) break;
    for (int k = 0; k < n; ++k) {
      if (closed[k]) continue;
      const double ng = g[u] + (v[k] - v[u]).norm();
      // Lazy: test the line of sight only when it would improve the vertex.
      if (ng >= g[k] || !checker.SegmentFree(v[u], v[k])) continue;
      g[k] = ng;
      parent[k] = u;
      open.push({ng + (v[1] - v[k]).norm(), k});
    }
  }
  if (!std::isfinite(g[1])) return std::nullopt;
  ReferencePath path;
  path.length_m = g[1];
  path.vertices = n;
  for (int k = 1; k >= 0; k = parent[k]) path.points.push_back(v[k]);
  std::reverse(path.points.begin(), path.points.end());
  return path;
}

}  // namespace pe::planner
