#include "agent/behaviour/visibility.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "agent/behaviour/visibility_step_codes.hpp"

// VisibilityField's distance field: the exact Euclidean distance transform (Build, BuildFrom), the
// incremental brushfire when cells become occupied (Update, AddBlocked), the occupancy fingerprint
// and the clearance queries. Rays are marched on it in visibility_march.cpp.

namespace pe::behaviour {

using step_codes::CodeFromDistance;
using step_codes::kBlockedCode;
using step_codes::kDistCapCells;
using step_codes::kSqrt2;

namespace {

// One-dimensional squared distance transform of f into d (Felzenszwalb & Huttenlocher 2012).
void Edt1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
           std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == kInf) continue;
    // Skip leading infinite parabolas.
    if (f[v[k]] == kInf) {
      v[k] = q;
      continue;
    }
    double s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = f[v[k]] == kInf ? kInf : dq * dq + f[v[k]];
  }
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
// The fingerprint is a sum over occupied cells, so that adding cells updates it in place.
std::uint64_t CellHash(std::size_t index) { return SplitMix64(static_cast<std::uint64_t>(index)); }
std::uint64_t SizeHash(int width, int height) {
  return SplitMix64((static_cast<std::uint64_t>(width) << 32) ^ static_cast<std::uint64_t>(height) ^
                    0x5eedull << 56);
}

}  // namespace

std::uint64_t OccupancyFingerprint(const OccupancyGrid& belief) {
  std::uint64_t h = SizeHash(belief.width(), belief.height());
  const auto& cells = belief.cells();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] == Cell::kOccupied) h += CellHash(i);
  }
  return h;
}

VisibilityField VisibilityField::Near(double max_clearance_m) {
  assert(max_clearance_m > 0.0);
  VisibilityField f;
  f.near_clearance_m_ = max_clearance_m;
  return f;
}

void VisibilityField::BuildFrom(const VisibilityField& full) {
  assert(full.near_clearance_m_ == 0.0 && !full.empty());
  // This field's own settings stay: the near clearance, the vector march; the generation goes on.
  const double clearance_m = near_clearance_m_;
  const bool vector_march = vector_march_;
  const std::uint64_t generation = generation_;
  *this = full;
  near_clearance_m_ = clearance_m;
  vector_march_ = vector_march;
  generation_ = generation + 1;
  last_change_local_ = false;
  lowered_.clear();
  SetCap();
  if (cap_cells_ >= full.cap_cells_) return;
  for (std::size_t i = 0; i < dist_.size(); ++i) {
    if (dist_[i] > cap_cells_) {
      dist_[i] = cap_cells_;
      step_[i] = CodeFromDistance(cap_cells_);
    }
  }
}

void VisibilityField::SetCap() {
  // ClearanceM needs the centre distance up to clearance / res + sqrt(2) / 2. A cell more keeps
  // the comparison exact, and sqrt(2) more keeps it out of the band below the cap where a capped
  // brushfire (which does not pass offers through capped cells) may differ from a full one; 16
  // cells keep the rays' steps from getting short.
  cap_cells_ =
      near_clearance_m_ > 0.0
          ? std::min(kDistCapCells, static_cast<float>(std::max(
                                        16.0, near_clearance_m_ / res_m_ + 1.5 * kSqrt2 + 1.0)))
          : kDistCapCells;
}

void VisibilityField::Build(const OccupancyGrid& belief) {
  width_ = belief.width();
  height_ = belief.height();
  res_m_ = belief.resolution_m();
  origin_ = belief.origin();
  SetCap();
  fingerprint_ = OccupancyFingerprint(belief);
  ++generation_;
  last_change_local_ = false;
  lowered_.clear();
  const int pw = width_ + 2;
  const int ph = height_ + 2;
  const std::size_t n = static_cast<std::size_t>(pw) * static_cast<std::size_t>(ph);
  std::vector<std::uint8_t> blocked(n, 1);
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      blocked[static_cast<std::size_t>(iy + 1) * pw + ix + 1] =
          belief.At(ix, iy) == Cell::kOccupied ? 1 : 0;
    }
  }
  // Exact squared Euclidean distance transform: columns, then rows.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> sq(n);
  const int longest = std::max(pw, ph);
  std::vector<double> f(static_cast<std::size_t>(longest)), d(static_cast<std::size_t>(longest));
  std::vector<int> v(static_cast<std::size_t>(longest));
  std::vector<double> z(static_cast<std::size_t>(longest) + 1);
  f.resize(static_cast<std::size_t>(ph));
  d.resize(static_cast<std::size_t>(ph));
  for (int ix = 0; ix < pw; ++ix) {
    for (int iy = 0; iy < ph; ++iy)
      f[iy] = blocked[static_cast<std::size_t>(iy) * pw + ix] ? 0.0 : kInf;
    Edt1d(f, d, v, z);
    for (int iy = 0; iy < ph; ++iy) sq[static_cast<std::size_t>(iy) * pw + ix] = d[iy];
  }
  f.resize(static_cast<std::size_t>(pw));
  d.resize(static_cast<std::size_t>(pw));
  dist_.resize(n);
  for (int iy = 0; iy < ph; ++iy) {
    const std::size_t row = static_cast<std::size_t>(iy) * pw;
    for (int ix = 0; ix < pw; ++ix) f[ix] = sq[row + ix];
    Edt1d(f, d, v, z);
    for (int ix = 0; ix < pw; ++ix) {
      dist_[row + ix] = std::min(cap_cells_, static_cast<float>(std::sqrt(d[ix])));
    }
  }
  // Byte codes of the safe step for ray marching: small enough to stay in the cache.
  step_.resize(n);
  for (std::size_t i = 0; i < n; ++i) step_[i] = CodeFromDistance(dist_[i]);
}

void VisibilityField::AddBlocked(std::span<const CellIndex> cells) {
  [[maybe_unused]] const bool done =
      AddBlockedWithin(cells, std::numeric_limits<std::size_t>::max());
  assert(done);
}

bool VisibilityField::AddBlockedWithin(std::span<const CellIndex> cells, std::size_t max_visits) {
  assert(!empty());
  // Brushfire from the new cells: each queue entry carries the obstacle cell it spreads from, and
  // a cell takes it when that is nearer than what it holds (distances only shrink). Only cells
  // whose distance changes are visited, and none beyond the cap.
  struct Item {
    int x, y;    // padded cell
    int ox, oy;  // padded obstacle cell
  };
  const int pw = width_ + 2;
  const std::uint64_t fingerprint_before = fingerprint_;
  std::vector<Item> queue;
  queue.reserve(cells.size() * 16);
  for (const CellIndex& c : cells) {
    if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) continue;
    const std::size_t i = static_cast<std::size_t>(c.y + 1) * pw + c.x + 1;
    if (dist_[i] == 0.0f) continue;
    dist_[i] = 0.0f;
    step_[i] = kBlockedCode;
    fingerprint_ += CellHash(static_cast<std::size_t>(c.y) * width_ + c.x);
    queue.push_back({c.x + 1, c.y + 1, c.x + 1, c.y + 1});
  }
  if (queue.empty()) return true;  // nothing changed
  ++generation_;
  last_change_local_ = false;  // until the fill is complete
  // The blocking ring has distance 0, so the fill never leaves the padded grid.
  for (std::size_t head = 0; head < queue.size(); ++head) {
    if (head >= max_visits) return false;
    const Item it = queue[head];
    for (int ny = it.y - 1; ny <= it.y + 1; ++ny) {
      for (int nx = it.x - 1; nx <= it.x + 1; ++nx) {
        const int ddx = nx - it.ox;
        const int ddy = ny - it.oy;
        const float d = std::sqrt(static_cast<float>(ddx * ddx + ddy * ddy));
        const std::size_t ni = static_cast<std::size_t>(ny) * pw + nx;
        if (d < dist_[ni]) {
          dist_[ni] = d;
          step_[ni] = CodeFromDistance(d);
          queue.push_back({nx, ny, it.ox, it.oy});
        }
      }
    }
  }
  // Every queue entry is a cell whose distance was lowered.
  lowered_.resize(queue.size());
  for (std::size_t k = 0; k < queue.size(); ++k) lowered_[k] = {queue[k].x - 1, queue[k].y - 1};
  last_change_local_ = true;
  previous_fingerprint_ = fingerprint_before;
  return true;
}

bool VisibilityField::Update(const OccupancyGrid& belief) {
  if (empty() || belief.width() != width_ || belief.height() != height_ ||
      belief.resolution_m() != res_m_ || belief.origin() != origin_) {
    Build(belief);
    return true;
  }
  std::vector<CellIndex> added;
  const std::vector<Cell>& cells = belief.cells();
  for (int iy = 0; iy < height_; ++iy) {
    const Cell* row = cells.data() + static_cast<std::size_t>(iy) * width_;
    const float* drow = dist_.data() + static_cast<std::size_t>(iy + 1) * (width_ + 2) + 1;
    for (int ix = 0; ix < width_; ++ix) {
      const bool occupied = row[ix] == Cell::kOccupied;
      if (occupied == (drow[ix] == 0.0f)) continue;
      if (!occupied) {  // a cell was cleared: distances grow, which the brushfire cannot do
        Build(belief);
        return true;
      }
      added.push_back({ix, iy});
    }
  }
  if (added.empty()) return false;
  // Many new cells at once (the first frames, a big reveal): a rebuild is as cheap.
  if (added.size() > kMaxIncrementalCells) {
    Build(belief);
    return true;
  }
  // New walls in open space change large regions (up to the cap around each new cell): past a
  // budget of visits a rebuild is cheaper, with the same result.
  if (!AddBlockedWithin(added, dist_.size() / 2)) Build(belief);
  return true;
}

double VisibilityField::ClearanceM(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return 0.0;
  const double e = CentreDistance(ix, iy);
  return e == 0.0 ? 0.0 : std::max(0.0, e - 0.5 * kSqrt2) * res_m_;
}

double VisibilityField::ClearanceM(const Vec2& p) const {
  const double inv_res = 1.0 / res_m_;
  return ClearanceM(static_cast<int>(std::floor((p.x() - origin_.x()) * inv_res)),
                    static_cast<int>(std::floor((p.y() - origin_.y()) * inv_res)));
}

float VisibilityField::ClearNeedCells(double clearance_m) const {
  // ClearanceM >= c  <=>  centre distance >= c / res + sqrt(2) / 2 (and the cell not blocking).
  return static_cast<float>(std::max(clearance_m / res_m_ + 0.5 * kSqrt2, 1e-6));
}

std::vector<std::uint8_t> VisibilityField::ClearMask(double clearance_m) const {
  const float need = ClearNeedCells(clearance_m);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(width_) * height_);
  const std::size_t pw = static_cast<std::size_t>(width_) + 2;
  for (int iy = 0; iy < height_; ++iy) {
    const float* row = dist_.data() + (iy + 1) * pw + 1;
    std::uint8_t* out = mask.data() + static_cast<std::size_t>(iy) * width_;
    for (int ix = 0; ix < width_; ++ix) out[ix] = row[ix] >= need ? 1 : 0;
  }
  return mask;
}

}  // namespace pe::behaviour
