#include "agent/behaviour/visibility.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>

// Where seeds may go: ReachableSet (the flood fill from the robot, and its shrinking after a local
// map change) and SeedCandidates (the reachable cells with a seed's clearance, and the draws of
// seeds over them). The seed choice itself (Algorithm 3) is in visibility.cpp.

namespace pe::behaviour {

ReachableSet::ReachableSet(const VisibilityField& field, const Vec2& start,
                           double passage_clearance_m, double start_radius_m)
    : width_(field.width()), height_(field.height()) {
  const std::size_t n = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  reach_.assign(n, 0);
  // Flood fill on a grid padded by one impassable cell, with linear indices: no bounds checks.
  // state: 0 impassable, 1 passable and not reached yet, 2 reached.
  const int pw = width_ + 2;
  const std::vector<std::uint8_t> clear = field.ClearMask(passage_clearance_m);
  std::vector<std::uint8_t> state(static_cast<std::size_t>(pw) * (height_ + 2), 0);
  for (int iy = 0; iy < height_; ++iy) {
    std::memcpy(state.data() + static_cast<std::size_t>(iy + 1) * pw + 1,
                clear.data() + static_cast<std::size_t>(iy) * width_, width_);
  }
  std::vector<int> queue;
  queue.reserve(n / 2);
  const auto push = [&](int i) {
    if (state[static_cast<std::size_t>(i)] != 1) return;
    state[static_cast<std::size_t>(i)] = 2;
    queue.push_back(i);
  };
  const auto padded = [pw](int ix, int iy) { return (iy + 1) * pw + ix + 1; };
  const double res = field.resolution_m();
  const int r_cells = static_cast<int>(std::ceil(start_radius_m / res));
  const CellIndex sc = field.CellOf(start);
  const int sx = sc.x;
  const int sy = sc.y;
  const bool inside = sx >= 0 && sy >= 0 && sx < width_ && sy < height_;
  if (inside && state[static_cast<std::size_t>(padded(sx, sy))] == 1) {
    push(padded(sx, sy));
  } else {
    for (int iy = std::max(0, sy - r_cells); iy <= std::min(height_ - 1, sy + r_cells); ++iy) {
      for (int ix = std::max(0, sx - r_cells); ix <= std::min(width_ - 1, sx + r_cells); ++ix) {
        const double ddx = (ix - sx) * res;
        const double ddy = (iy - sy) * res;
        if (ddx * ddx + ddy * ddy <= start_radius_m * start_radius_m) push(padded(ix, iy));
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    push(i + 1);
    push(i - 1);
    push(i + pw);
    push(i - pw);
  }
  for (int iy = 0; iy < height_; ++iy) {
    const std::uint8_t* row = state.data() + static_cast<std::size_t>(iy + 1) * pw + 1;
    std::uint8_t* out = reach_.data() + static_cast<std::size_t>(iy) * width_;
    for (int ix = 0; ix < width_; ++ix) out[ix] = row[ix] == 2 ? 1 : 0;
  }
  count_ = queue.size();
}

bool ReachableSet::Shrink(const VisibilityField& field, double passage_clearance_m) {
  assert(field.width() == width_ && field.height() == height_ && field.last_change_local());
  // reach_ values while shrinking: 1 in the set, 2 lost (in the set before, now too tight), 3 lost
  // and put in a cluster.
  constexpr std::uint8_t kIn = 1, kLost = 2, kClustered = 3;
  const auto idx = [this](int ix, int iy) {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(ix);
  };
  const auto on_map = [this](int ix, int iy) {
    return ix >= 0 && iy >= 0 && ix < width_ && iy < height_;
  };
  std::vector<CellIndex> lost;
  for (const CellIndex& c : field.lowered()) {
    std::uint8_t& r = reach_[idx(c.x, c.y)];
    if (r != kIn || field.HasClearance(c.x, c.y, passage_clearance_m)) continue;
    r = kLost;
    lost.push_back(c);
  }
  if (lost.empty()) return true;
  count_ -= lost.size();
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  // A path of the old set that enters the lost cells stays in one 4-connected cluster of them
  // until it leaves again next to that cluster. So the set is still one component when, for
  // every cluster, the set's cells next to it are connected to each other: checked by a fill
  // within the cluster's box and a margin for the detour. A big cluster is cheaper to redo.
  constexpr int kMarginCells = 16;
  const std::size_t max_window = reach_.size() / 8;
  std::vector<CellIndex> cluster, queue;
  std::vector<std::uint8_t> mark;  // window-local: 1 next to the cluster (to reach), 2 reached
  bool connected = true;
  for (const CellIndex& start : lost) {
    if (!connected) break;
    if (reach_[idx(start.x, start.y)] == kClustered) continue;
    cluster.assign(1, start);
    reach_[idx(start.x, start.y)] = kClustered;
    CellIndex lo = start, hi = start;
    for (std::size_t head = 0; head < cluster.size(); ++head) {
      const CellIndex c = cluster[head];
      for (int k = 0; k < 4; ++k) {
        const int nx = c.x + kDx[k], ny = c.y + kDy[k];
        if (!on_map(nx, ny) || reach_[idx(nx, ny)] != kLost) continue;
        reach_[idx(nx, ny)] = kClustered;
        cluster.push_back({nx, ny});
        lo = {std::min(lo.x, nx), std::min(lo.y, ny)};
        hi = {std::max(hi.x, nx), std::max(hi.y, ny)};
      }
    }
    const int x0 = std::max(lo.x - kMarginCells, 0), x1 = std::min(hi.x + kMarginCells, width_ - 1);
    const int y0 = std::max(lo.y - kMarginCells, 0),
              y1 = std::min(hi.y + kMarginCells, height_ - 1);
    const int ww = x1 - x0 + 1;
    const std::size_t window = static_cast<std::size_t>(ww) * static_cast<std::size_t>(y1 - y0 + 1);
    if (window > max_window) {
      connected = false;
      break;
    }
    mark.assign(window, 0);
    const auto local = [&](int ix, int iy) {
      return static_cast<std::size_t>(iy - y0) * static_cast<std::size_t>(ww) +
             static_cast<std::size_t>(ix - x0);
    };
    std::size_t pending = 0;
    for (const CellIndex& c : cluster) {
      for (int k = 0; k < 4; ++k) {
        const int nx = c.x + kDx[k], ny = c.y + kDy[k];
        if (!on_map(nx, ny) || reach_[idx(nx, ny)] != kIn || mark[local(nx, ny)] != 0) continue;
        mark[local(nx, ny)] = 1;
        ++pending;
        if (pending == 1) queue.assign(1, {nx, ny});
      }
    }
    if (pending == 0) continue;  // the cluster was all the set held here
    mark[local(queue[0].x, queue[0].y)] = 2;
    --pending;
    for (std::size_t head = 0; head < queue.size() && pending > 0; ++head) {
      const CellIndex c = queue[head];
      for (int k = 0; k < 4; ++k) {
        const int nx = c.x + kDx[k], ny = c.y + kDy[k];
        if (nx < x0 || nx > x1 || ny < y0 || ny > y1 || reach_[idx(nx, ny)] != kIn) continue;
        std::uint8_t& m = mark[local(nx, ny)];
        if (m == 2) continue;
        pending -= m;  // next to the cluster, and now known to be connected
        m = 2;
        queue.push_back({nx, ny});
      }
    }
    connected = pending == 0;
  }
  for (const CellIndex& c : lost) reach_[idx(c.x, c.y)] = 0;
  return connected && count_ > 0;
}

SeedCandidates::SeedCandidates(const VisibilityField& field, const ReachableSet& reach,
                               double seed_clearance_m)
    : field_(&field) {
  const int w = field.width();
  const int h = field.height();
  is_candidate_ = field.ClearMask(seed_clearance_m);
  const std::uint8_t* reached = reach.cells().data();
  for (std::size_t i = 0; i < is_candidate_.size(); ++i) is_candidate_[i] &= reached[i];
  // Candidates per row instead of a list of cells: a fresh list of a mostly open map is megabytes
  // of page faults on every re-choose.
  row_start_.assign(static_cast<std::size_t>(h) + 1, 0);
  for (int iy = 0; iy < h; ++iy) {
    const std::uint8_t* row = is_candidate_.data() + static_cast<std::size_t>(iy) * w;
    std::size_t count = 0;
    for (int ix = 0; ix < w; ++ix) count += row[ix];
    row_start_[static_cast<std::size_t>(iy) + 1] = row_start_[static_cast<std::size_t>(iy)] + count;
  }
}

void SeedCandidates::Shrink(const VisibilityField& field, const ReachableSet& reach,
                            double seed_clearance_m) {
  const int w = field.width();
  std::vector<std::size_t> row_count(row_start_.size() - 1);
  for (std::size_t iy = 0; iy < row_count.size(); ++iy) {
    row_count[iy] = row_start_[iy + 1] - row_start_[iy];
  }
  bool changed = false;
  for (const CellIndex& c : field.lowered()) {
    std::uint8_t& cand = is_candidate_[static_cast<std::size_t>(c.y) * w + c.x];
    if (cand == 0 ||
        (reach.Reachable(c.x, c.y) && field.HasClearance(c.x, c.y, seed_clearance_m))) {
      continue;
    }
    cand = 0;
    --row_count[static_cast<std::size_t>(c.y)];
    changed = true;
  }
  if (!changed) return;
  for (std::size_t iy = 0; iy < row_count.size(); ++iy) {
    row_start_[iy + 1] = row_start_[iy] + row_count[iy];
  }
}

CellIndex SeedCandidates::Nth(std::size_t k) const {
  assert(k < size());
  // The row holding the k-th candidate (row-major order), then the cell in it.
  const auto it = std::upper_bound(row_start_.begin(), row_start_.end(), k);
  const int iy = static_cast<int>(it - row_start_.begin()) - 1;
  std::size_t left = k - row_start_[static_cast<std::size_t>(iy)];
  const std::uint8_t* row = is_candidate_.data() + static_cast<std::size_t>(iy) * field_->width();
  // Eight cells at a time: the flags are 0 or 1 bytes, so a word's popcount counts its candidates.
  int ix = 0;
  for (; ix + 8 <= field_->width(); ix += 8) {
    std::uint64_t word;
    std::memcpy(&word, row + ix, sizeof word);
    const auto count = static_cast<std::size_t>(std::popcount(word));
    if (left < count) break;
    left -= count;
  }
  for (;; ++ix) {
    if (row[ix] && left-- == 0) return {ix, iy};
  }
}

bool SeedCandidates::Contains(const Vec2& p) const {
  const CellIndex c = field_->CellOf(p);
  if (c.x < 0 || c.y < 0 || c.x >= field_->width() || c.y >= field_->height()) return false;
  return is_candidate_[static_cast<std::size_t>(c.y) * field_->width() + c.x] != 0;
}

std::vector<Vec2> SeedCandidates::Uniform(int n, std::mt19937_64& rng) const {
  std::vector<Vec2> seeds;
  if (empty()) return seeds;
  std::uniform_int_distribution<std::size_t> pick(0, size() - 1);
  seeds.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const CellIndex c = Nth(pick(rng));
    seeds.push_back(field_->CellCentre(c.x, c.y));
  }
  return seeds;
}

std::vector<Vec2> SeedCandidates::InDisc(const Vec2& centre, double radius_m, int n,
                                         std::mt19937_64& rng) const {
  std::vector<Vec2> in_disc;
  const double res = field_->resolution_m();
  const CellIndex c = field_->CellOf(centre);
  const int r = static_cast<int>(std::ceil(radius_m / res)) + 1;
  const int x0 = std::max(0, c.x - r);
  const int x1 = std::min(field_->width() - 1, c.x + r);
  const int y0 = std::max(0, c.y - r);
  const int y1 = std::min(field_->height() - 1, c.y + r);
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      if (!is_candidate_[static_cast<std::size_t>(iy) * field_->width() + ix]) continue;
      const Vec2 p = field_->CellCentre(ix, iy);
      if ((p - centre).squaredNorm() <= radius_m * radius_m) in_disc.push_back(p);
    }
  }
  if (static_cast<int>(in_disc.size()) <= n) return in_disc;
  std::vector<Vec2> seeds;
  seeds.reserve(static_cast<std::size_t>(n));
  std::uniform_int_distribution<std::size_t> pick(0, in_disc.size() - 1);
  for (int i = 0; i < n; ++i) seeds.push_back(in_disc[pick(rng)]);
  return seeds;
}

}  // namespace pe::behaviour
