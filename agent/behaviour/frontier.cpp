#include "agent/behaviour/frontier.hpp"

#include <algorithm>

namespace pe::behaviour {

std::vector<std::uint8_t> FrontierCells(const OccupancyGrid& belief) {
  const int w = belief.width();
  const int h = belief.height();
  std::vector<std::uint8_t> frontier(static_cast<std::size_t>(w) * h, 0);
  const auto unknown = [&](int ix, int iy) {
    return belief.InBounds(ix, iy) && belief.At(ix, iy) == Cell::kUnknown;
  };
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      if (belief.At(ix, iy) != Cell::kFree) continue;
      if (unknown(ix + 1, iy) || unknown(ix - 1, iy) || unknown(ix, iy + 1) ||
          unknown(ix, iy - 1)) {
        frontier[static_cast<std::size_t>(iy) * w + ix] = 1;
      }
    }
  }
  return frontier;
}

std::vector<int> LabelFrontierRegions(const OccupancyGrid& belief,
                                      std::span<const std::uint8_t> frontier,
                                      std::vector<int>& labels) {
  const int w = belief.width();
  const int h = belief.height();
  labels.assign(frontier.size(), 0);
  std::vector<int> sizes = {0};
  std::vector<CellIndex> stack;
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const std::size_t i = static_cast<std::size_t>(iy) * w + ix;
      if (!frontier[i] || labels[i]) continue;
      const int id = static_cast<int>(sizes.size());
      int size = 0;
      labels[i] = id;
      stack.push_back({ix, iy});
      while (!stack.empty()) {
        const CellIndex c = stack.back();
        stack.pop_back();
        ++size;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = c.x + dx;
            const int ny = c.y + dy;
            if (!belief.InBounds(nx, ny)) continue;
            const std::size_t ni = static_cast<std::size_t>(ny) * w + nx;
            if (frontier[ni] && !labels[ni]) {
              labels[ni] = id;
              stack.push_back({nx, ny});
            }
          }
        }
      }
      sizes.push_back(size);
    }
  }
  return sizes;
}

std::optional<Vec2> NearestFrontier(const OccupancyGrid& belief, const SeedCandidates& candidates,
                                    const ReachableSet& reach, const Vec2& start,
                                    int min_region_cells) {
  const int w = belief.width();
  const int h = belief.height();
  const std::vector<std::uint8_t> frontier = FrontierCells(belief);
  std::vector<int> labels;
  const std::vector<int> sizes = LabelFrontierRegions(belief, frontier, labels);
  // Breadth-first over known-free reachable cells: the first good frontier cell is the nearest
  // by 4-connected path length. Ties go to the order of the neighbour visits (deterministic).
  std::vector<std::uint8_t> seen(frontier.size(), 0);
  std::vector<CellIndex> queue;
  const auto walkable = [&](int ix, int iy) {
    return reach.Reachable(ix, iy) && belief.At(ix, iy) == Cell::kFree;
  };
  const auto push = [&](int ix, int iy) {
    if (!walkable(ix, iy)) return;
    std::uint8_t& s = seen[static_cast<std::size_t>(iy) * w + ix];
    if (s) return;
    s = 1;
    queue.push_back({ix, iy});
  };
  const CellIndex sc = belief.WorldToCell(start);
  push(sc.x, sc.y);
  if (queue.empty()) {
    // Standing close to a wall or on a cell not yet seen: start from the walkable cells nearby.
    constexpr int kStartCells = 24;
    for (int iy = std::max(0, sc.y - kStartCells); iy <= std::min(h - 1, sc.y + kStartCells);
         ++iy) {
      for (int ix = std::max(0, sc.x - kStartCells); ix <= std::min(w - 1, sc.x + kStartCells);
           ++ix) {
        push(ix, iy);
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const CellIndex c = queue[head];
    const std::size_t i = static_cast<std::size_t>(c.y) * w + c.x;
    if (frontier[i] && sizes[static_cast<std::size_t>(labels[i])] >= min_region_cells) {
      const Vec2 p = belief.CellCenter(c.x, c.y);
      if (candidates.Contains(p)) return p;
    }
    push(c.x + 1, c.y);
    push(c.x - 1, c.y);
    push(c.x, c.y + 1);
    push(c.x, c.y - 1);
  }
  return std::nullopt;
}

FrontierBehaviour::FrontierBehaviour(const FrontierSettings& settings)
    : settings_(settings),
      clock_(kModeNames.size()),
      rechoose_(settings.rechoose_hz),
      fields_(FieldCache::NearClearanceFor(settings.seeds)) {}

BehaviourOutput FrontierBehaviour::Step(const BehaviourInput& in) {
  if (walking_ && in.now_s >= walk_until_s_) {
    walking_ = false;
    goal_.reset();  // the old target may be what trapped us
  } else if (!walking_ && in.stuck) {
    walking_ = true;
    walk_until_s_ = in.now_s + settings_.random_walk_s;
  }
  if (!walking_) UpdateTarget(in);
  clock_.Update(in.now_s, walking_ ? 1 : 0);
  BehaviourOutput out;
  out.mode = walking_ ? 1 : 0;
  out.mode_name = kModeNames[static_cast<std::size_t>(out.mode)];
  out.goal = goal_;
  out.random_walk = walking_;
  return out;
}

void FrontierBehaviour::UpdateTarget(const BehaviourInput& in) {
  if (!rechoose_.Ready(in.now_s)) return;
  const Vec2 here = in.pose.position();
  bool need = !goal_ || in.target_unreachable || in.target_reached ||
              (here - *goal_).norm() <= settings_.arrive_radius_m;
  if (!need) {
    // Still a frontier cell? (It stops being one once its unknown neighbours have been seen.)
    const CellIndex c = in.belief.WorldToCell(*goal_);
    const auto unknown = [&](int ix, int iy) {
      return in.belief.InBounds(ix, iy) && in.belief.At(ix, iy) == Cell::kUnknown;
    };
    need = !(unknown(c.x + 1, c.y) || unknown(c.x - 1, c.y) || unknown(c.x, c.y + 1) ||
             unknown(c.x, c.y - 1));
  }
  if (!need) return;
  rechoose_.Fire(in.now_s);
  fields_.Update(in.belief);
  const SeedCandidates& cands = candidates_.Update(fields_.field(), here, settings_.seeds);
  const std::optional<Vec2> target =
      NearestFrontier(in.belief, cands, candidates_.reach(), here, settings_.min_region_cells);
  if (target) {
    goal_ = target;
    ++choices_;
  } else if (goal_ &&
             (in.target_unreachable || (here - *goal_).norm() <= settings_.arrive_radius_m)) {
    goal_.reset();  // nothing left to explore that the robot can reach
  }
}

}  // namespace pe::behaviour
