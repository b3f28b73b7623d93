#include "agent/behaviour/visibility.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__)
#define PE_VISIBILITY_AVX2 1
#include <immintrin.h>
#else
#define PE_VISIBILITY_AVX2 0
#endif

namespace pe::behaviour {

namespace {

constexpr double kSqrt2 = 1.41421356237309515;
// Step margin: sqrt(2) plus room for the float rounding of the stored distances and for the
// incremental update's 8-neighbour propagation (see AddBlocked).
constexpr double kStepMargin = kSqrt2 + 0.05;
// Safe step codes: 0 = blocking cell; k >= 1: from anywhere in the cell a step of StepCells(k)
// cells meets no blocking cell. Quarter cells up to 32 cells, half cells beyond, up to 95.5.
constexpr std::uint8_t kBlockedCode = 0;
constexpr double kFineCells = 32.0;
constexpr int kFineCodes = 129;  // codes 1..129: (k - 1) / 4
constexpr double StepCellsOf(int code) {
  return code <= kFineCodes ? (code - 1) * 0.25 : kFineCells + (code - kFineCodes) * 0.5;
}
std::uint8_t CodeOf(double safe_cells) {
  if (safe_cells < kFineCells) return static_cast<std::uint8_t>(1 + std::floor(safe_cells * 4.0));
  return static_cast<std::uint8_t>(
      std::min(255.0, kFineCodes + std::floor((safe_cells - kFineCells) * 2.0)));
}
// Distances are kept exact up to this many cells and clamped to it beyond: every use (step codes,
// clearances) needs no more, and the incremental update only has to reach this far.
constexpr float kDistCapCells = static_cast<float>(StepCellsOf(255) + kStepMargin + 0.5);

struct StepTable {
  std::array<double, 256> cells{};
  constexpr StepTable() {
    for (int k = 1; k < 256; ++k) cells[static_cast<std::size_t>(k)] = StepCellsOf(k);
  }
};
constexpr StepTable kStepTable;
// Rays per bounded march (BoundedScore marches in chunks of this many).
constexpr std::size_t kMaxBoundedRays = 256;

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

}  // namespace

double VisibilityScore(const OccupancyGrid& belief, Vec2 p, int rays, double max_range_m) {
  double sum = 0.0;
  for (const Vec2& dir : RayDirections(rays)) sum += pe::CastRay(belief, p, dir, max_range_m);
  return sum;
}

std::vector<Vec2> RayDirections(int rays) {
  assert(rays > 0);
  std::vector<Vec2> dirs;
  dirs.reserve(static_cast<std::size_t>(rays));
  for (int k = 0; k < rays; ++k) {
    const double a = 2.0 * kPi * k / rays;
    dirs.emplace_back(std::cos(a), std::sin(a));
  }
  return dirs;
}

namespace {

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

std::uint8_t CodeFromDistance(float dist_cells) {
  if (dist_cells == 0.0f) return kBlockedCode;
  return CodeOf(std::max(0.0, static_cast<double>(dist_cells) - kStepMargin));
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
  const double clearance_m = near_clearance_m_;
  const std::uint64_t generation = generation_;
  *this = full;
  near_clearance_m_ = clearance_m;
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

RayTable::RayTable(std::span<const Vec2> dirs) {
  // A point on a cell boundary belongs to the cell the ray enters (as in the exact traversal):
  // positions are shifted this far along the direction's signs before flooring [cells].
  constexpr double kBoundaryBias = 1e-9;
  constexpr double kHuge = 1e300;
  rays_.reserve(dirs.size());
  for (const Vec2& dir : dirs) {
    RayConst r;
    r.dx = dir.x();
    r.dy = dir.y();
    // A zero component keeps to the cell above / right of a grid line, as the exact traversal.
    const bool pos_x = r.dx >= 0.0;
    const bool pos_y = r.dy >= 0.0;
    const double inv_x = r.dx != 0.0 ? 1.0 / std::abs(r.dx) : kHuge;
    const double inv_y = r.dy != 0.0 ? 1.0 / std::abs(r.dy) : kHuge;
    r.sinv_x = pos_x ? inv_x : -inv_x;
    r.sinv_y = pos_y ? inv_y : -inv_y;
    r.off_x = pos_x ? 1.0 : 0.0;
    r.off_y = pos_y ? 1.0 : 0.0;
    r.bias_x = pos_x ? kBoundaryBias : -kBoundaryBias;
    r.bias_y = pos_y ? kBoundaryBias : -kBoundaryBias;
    rays_.push_back(r);
  }
}

namespace {

// One step of ray r from t [cells] (gx, gy: the origin in padded cell coordinates): returns the
// next t and sets code to the step code of the cell at t. The scalar marches take their steps
// here; MarchAvx2 does the same operations in the same order, four rays at a time, so that every
// march gives the same lengths bit for bit.
inline double MarchStep(const RayConst& r, double gx, double gy, double t, const std::uint8_t* step,
                        std::size_t pw, std::uint8_t& code) {
  const double px = gx + t * r.dx;
  const double py = gy + t * r.dy;
  const int ix = static_cast<int>(px + r.bias_x);  // floor: positive
  const int iy = static_cast<int>(py + r.bias_y);
  code = step[static_cast<std::size_t>(iy) * pw + ix];
  // Distance to the cell's exit: at least the boundary bias, so every step makes progress.
  const double exit_x = (ix + r.off_x - px) * r.sinv_x;
  const double exit_y = (iy + r.off_y - py) * r.sinv_y;
  return t + std::max(kStepTable.cells[code], std::min(exit_x, exit_y));
}

// The order in which a march takes its rays. A bounded march gives up on a seed once the rays
// finished so far fall short of the best by enough, so it pays to finish first the rays that fall
// short most. Rays next to each other tend to end alike (the same wall), so every kStride-th ray
// (a coarse ray) goes first, and then the rays round the coarse ray that fell shortest below its
// cap among those finished, in index order. The order decides only how soon a seed is given up
// on: lengths and scores do not depend on it. An unbounded march takes the rays in index order.
class RayOrder {
 public:
  static constexpr std::size_t kStride = 12;

  RayOrder(std::size_t n, bool by_shortfall) : n_(n) {
    if (!by_shortfall || n < 2 * kStride) return;  // index order
    assert(n <= kMaxBoundedRays);
    buckets_ = (n + kStride - 1) / kStride;
    // Bucket b: the rays i with (i + kStride / 2) / kStride == b (the last ones wrap round to
    // bucket 0), a circular run of indices with the coarse ray b * kStride in it.
    for (std::size_t b = 0; b < buckets_; ++b) {
      const std::size_t c = b * kStride;
      std::size_t first = c - kStride / 2;
      std::size_t last = std::min(c + kStride / 2 - 1, n - 1);
      if (b == 0) {
        first = kStride * buckets_ - kStride / 2;
        if (first >= n) first = 0;
        last = kStride / 2 - 1;
      }
      cursor_[b] = static_cast<std::uint16_t>(first);
      left_[b] = static_cast<std::uint16_t>((last + n - first) % n);  // all but the coarse ray
      shortfall_[b] = -1.0;  // its coarse ray is not finished
    }
  }

  // The next ray to march, n when there is none.
  std::size_t Next() {
    if (buckets_ == 0) return next_ < n_ ? next_++ : n_;
    if (next_ < buckets_) return kStride * next_++;  // the coarse rays first
    if (current_ >= buckets_ || left_[current_] == 0) {
      // The bucket that fell shortest with rays left; else any with rays left.
      current_ = buckets_;
      for (std::size_t b = 0; b < buckets_; ++b) {
        if (left_[b] != 0 && (current_ == buckets_ || shortfall_[b] > shortfall_[current_])) {
          current_ = b;
        }
      }
      if (current_ == buckets_) return n_;
    }
    std::size_t i = cursor_[current_];
    if (i % kStride == 0 && i / kStride == current_) i = i + 1 == n_ ? 0 : i + 1;  // coarse
    cursor_[current_] = static_cast<std::uint16_t>(i + 1 == n_ ? 0 : i + 1);
    --left_[current_];
    return i;
  }

  // Ray i has finished, shortfall [m] below its cap.
  void Finished(std::size_t i, double shortfall) {
    if (buckets_ == 0 || i % kStride != 0) return;
    const std::size_t b = i / kStride;
    shortfall_[b] = shortfall;
    if (left_[b] != 0 && (current_ >= buckets_ || shortfall > shortfall_[current_])) current_ = b;
  }

 private:
  static constexpr std::size_t kMaxBuckets = (kMaxBoundedRays + kStride - 1) / kStride;
  std::size_t n_;
  std::size_t buckets_ = 0;  // 0: index order
  std::size_t next_ = 0;     // index order: the next ray; else the next coarse ray
  std::size_t current_ = std::numeric_limits<std::size_t>::max();  // the bucket rays come from
  std::array<std::uint16_t, kMaxBuckets> cursor_;                  // the bucket's next ray
  std::array<std::uint16_t, kMaxBuckets> left_;                    // rays left in it
  std::array<double, kMaxBuckets> shortfall_;  // its coarse ray's; -1 until it has finished
};

#if PE_VISIBILITY_AVX2

bool HasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif  // PE_VISIBILITY_AVX2

std::atomic<bool> g_vector_march{true};

#if PE_VISIBILITY_AVX2

// Padded grids up to this many cells: cell indices are 32-bit vector lanes.
constexpr std::size_t kMaxAvx2Cells = (std::size_t{1} << 31) - 1;

struct MarchGrid {
  const std::uint8_t* step;  // padded step codes
  int pw;                    // padded width
  double gx, gy;             // the origin in padded cell coordinates
  double max_t;              // [cells]
  double res_m;
  double max_range_m;
};

// StepCellsOf(code) is exact in quarter cells: max(code - 1, 2 * code - 130) of them for code >= 1
// (what the vector march computes instead of a table look-up).
constexpr bool QuartersMatchTheStepTable() {
  for (int code = 1; code < 256; ++code) {
    const int quarters = std::max(code - 1, 2 * code - (2 * kFineCodes - 128));
    if (quarters * 0.25 != StepCellsOf(code)) return false;
  }
  return true;
}
static_assert(QuartersMatchTheStepTable());

// Lanes of v[0..3] where mask is set := x.
__attribute__((target("avx2"))) inline void SetLane(double* v, __m256d mask, double x) {
  _mm256_store_pd(v, _mm256_blendv_pd(_mm256_load_pd(v), _mm256_set1_pd(x), mask));
}

// March<kLanes, kBounded> with AVX2: 16 rays in flight, four to a vector. Per lane the operations
// are MarchStep's, in the same order (IEEE: the same results), and a ray's length is taken as the
// scalar march takes it; minpd / maxpd take their operands in the order that gives std::min /
// std::max's result. The bounded march gives up on the same test, after each finished ray.

template <bool kBounded>
__attribute__((target("avx2"))) bool MarchAvx2(const MarchGrid& grid, const RayConst* rays,
                                               std::size_t n, double* out, const double* cap_m,
                                               double unfinished_cap, ScoreBounds bounds) {
  constexpr int kGroups = 4;
  constexpr int kLanes = 4 * kGroups;
  // Lane state, one array per quantity (a group of four lanes is one vector).
  alignas(32) double t[kLanes], dx[kLanes], dy[kLanes], sx[kLanes], sy[kLanes];
  alignas(32) double ox[kLanes], oy[kLanes], bx[kLanes], by[kLanes];
  alignas(16) std::int32_t code[kLanes];
  std::size_t ray[kLanes];
  std::uint32_t live = 0;  // lanes marching a ray
  RayOrder order(n, kBounded);
  const auto start = [&](int lane, std::size_t i) {
    const RayConst& r = rays[i];
    t[lane] = 0.0;
    dx[lane] = r.dx;
    dy[lane] = r.dy;
    sx[lane] = r.sinv_x;
    sy[lane] = r.sinv_y;
    ox[lane] = r.off_x;
    oy[lane] = r.off_y;
    bx[lane] = r.bias_x;
    by[lane] = r.bias_y;
    ray[lane] = i;
    live |= 1u << lane;
  };
  for (int lane = 0; lane < kLanes; ++lane) {
    const std::size_t i = order.Next();
    if (i < n) {
      start(lane, i);
    } else {
      // Idle: stays at the origin with a t past the range, so that it never goes on.
      start(lane, 0);
      live &= ~(1u << lane);
      dx[lane] = 0.0;
      dy[lane] = 0.0;
      t[lane] = 2.0 * grid.max_t + 1.0;
    }
  }
  double done_sum = 0.0;
  const __m256d gxv = _mm256_set1_pd(grid.gx);
  const __m256d gyv = _mm256_set1_pd(grid.gy);
  const __m256d max_tv = _mm256_set1_pd(grid.max_t);
  const __m128i pwv = _mm_set1_epi32(grid.pw);
  const __m128i one_int = _mm_set1_epi32(1);
  const __m128i q130 = _mm_set1_epi32(2 * kFineCodes - 128);
  const __m256d quarter = _mm256_set1_pd(0.25);
  const __m256i lane_id = _mm256_setr_epi64x(0, 1, 2, 3);
  while (live != 0) {
    std::uint32_t ended = 0;
    for (int g = 0; g < kGroups; ++g) {
      const int o = 4 * g;
      const __m256d tv = _mm256_load_pd(t + o);
      const __m256d px = _mm256_add_pd(gxv, _mm256_mul_pd(tv, _mm256_load_pd(dx + o)));
      const __m256d py = _mm256_add_pd(gyv, _mm256_mul_pd(tv, _mm256_load_pd(dy + o)));
      const __m128i ix = _mm256_cvttpd_epi32(_mm256_add_pd(px, _mm256_load_pd(bx + o)));
      const __m128i iy = _mm256_cvttpd_epi32(_mm256_add_pd(py, _mm256_load_pd(by + o)));
      const __m128i index = _mm_add_epi32(_mm_mullo_epi32(iy, pwv), ix);
      alignas(16) std::int32_t at[4];
      _mm_store_si128(reinterpret_cast<__m128i*>(at), index);
      const __m128i c =
          _mm_setr_epi32(grid.step[at[0]], grid.step[at[1]], grid.step[at[2]], grid.step[at[3]]);
      const __m256d exit_x = _mm256_mul_pd(
          _mm256_sub_pd(_mm256_add_pd(_mm256_cvtepi32_pd(ix), _mm256_load_pd(ox + o)), px),
          _mm256_load_pd(sx + o));
      const __m256d exit_y = _mm256_mul_pd(
          _mm256_sub_pd(_mm256_add_pd(_mm256_cvtepi32_pd(iy), _mm256_load_pd(oy + o)), py),
          _mm256_load_pd(sy + o));
      // std::min(exit_x, exit_y) is exit_y < exit_x ? exit_y : exit_x, as minpd(exit_y, exit_x);
      // std::max(cells, m) is cells < m ? m : cells, as maxpd(m, cells).
      const __m256d m = _mm256_min_pd(exit_y, exit_x);
      // The safe step of code c, StepCellsOf(c) (exact in quarter cells), for c >= 1.
      const __m128i quarters =
          _mm_max_epi32(_mm_sub_epi32(c, one_int), _mm_sub_epi32(_mm_add_epi32(c, c), q130));
      const __m256d safe = _mm256_mul_pd(_mm256_cvtepi32_pd(quarters), quarter);
      const __m256d next_t = _mm256_add_pd(tv, _mm256_max_pd(m, safe));
      const __m256d blocked =
          _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_cmpeq_epi32(c, _mm_setzero_si128())));
      const __m256d goes_on = _mm256_andnot_pd(blocked, _mm256_cmp_pd(next_t, max_tv, _CMP_LE_OQ));
      _mm256_store_pd(t + o, _mm256_blendv_pd(tv, next_t, goes_on));
      _mm_store_si128(reinterpret_cast<__m128i*>(code + o), c);
      ended |= static_cast<std::uint32_t>(_mm256_movemask_pd(goes_on) ^ 0xf) << o;
    }
    ended &= live;
    while (ended != 0) {
      const int lane = __builtin_ctz(ended);
      ended &= ended - 1;
      // t kept its value: the length is the scalar march's.
      const double length = code[lane] == kBlockedCode ? std::min(t[lane], grid.max_t) * grid.res_m
                                                       : grid.max_range_m;
      out[ray[lane]] = length;
      if constexpr (kBounded) {
        done_sum += length;
        unfinished_cap -= cap_m[ray[lane]];
        if (done_sum + unfinished_cap <= bounds.above || done_sum >= bounds.below) return false;
        order.Finished(ray[lane], cap_m[ray[lane]] - length);
      }
      const std::size_t i = order.Next();
      if (i < n) {
        // Whole-vector writes, so that the next loads of the group are forwarded from them.
        const RayConst& r = rays[i];
        const int o = lane & ~3;
        const __m256d mask =
            _mm256_castsi256_pd(_mm256_cmpeq_epi64(lane_id, _mm256_set1_epi64x(lane & 3)));
        SetLane(t + o, mask, 0.0);
        SetLane(dx + o, mask, r.dx);
        SetLane(dy + o, mask, r.dy);
        SetLane(sx + o, mask, r.sinv_x);
        SetLane(sy + o, mask, r.sinv_y);
        SetLane(ox + o, mask, r.off_x);
        SetLane(oy + o, mask, r.off_y);
        SetLane(bx + o, mask, r.bias_x);
        SetLane(by + o, mask, r.bias_y);
        ray[lane] = i;
      } else {
        live &= ~(1u << lane);
      }
    }
  }
  return true;
}

#endif  // PE_VISIBILITY_AVX2

}  // namespace

bool SetVectorMarch(bool enabled) { return g_vector_march.exchange(enabled); }

bool VectorMarchAvailable() {
#if PE_VISIBILITY_AVX2
  return HasAvx2();
#else
  return false;
#endif
}

// Ray marching: from the current point, step by the larger of two safe steps: the cell's
// sphere-tracing bound (no blocking cell within it) and the distance to the cell's exit (the cell
// itself is free). Near walls this is the exact cell-by-cell traversal, in the open it leaps.
// The step is computed the same way every time, so several rays interleave without branches.
template <int kLanes, bool kBounded>
bool VisibilityField::March(const Vec2& origin, const RayConst* rays, std::size_t n,
                            double max_range_m, double* out, ScoreBounds bounds) const {
  const double inv_res = 1.0 / res_m_;
  const double gx = (origin.x() - origin_.x()) * inv_res + 1.0;
  const double gy = (origin.y() - origin_.y()) * inv_res + 1.0;
  const double max_t = max_range_m * inv_res;
  const std::size_t pw = static_cast<std::size_t>(width_) + 2;
  // An origin in the blocking ring or beyond sees nothing. From inside, the ring stops every ray
  // before it can leave the padded grid, so the loop needs no bounds checks.
  if (!(gx >= 0.5 && gy >= 0.5 && gx < width_ + 1.5 && gy < height_ + 1.5)) {
    for (std::size_t i = 0; i < n; ++i) out[i] = 0.0;
    return !kBounded || bounds.above < 0.0;
  }
  // Bounds on the sum: the finished rays' lengths plus, per unfinished ray, what it can reach at
  // most: max_range_m or the map's edge (the blocking ring), whichever is nearer.
  double done_sum = 0.0;
  double unfinished_cap = 0.0;
  std::array<double, kMaxBoundedRays> cap_m;
  if constexpr (kBounded) {
    assert(n <= kMaxBoundedRays);
    const double w = width_;
    const double h = height_;
    for (std::size_t i = 0; i < n; ++i) {
      const RayConst& r = rays[i];
      const double edge =
          std::min((1.0 + w * r.off_x - gx) * r.sinv_x, (1.0 + h * r.off_y - gy) * r.sinv_y);
      cap_m[i] = std::clamp(edge * res_m_, 0.0, max_range_m);
      unfinished_cap += cap_m[i];
    }
  }
  const std::uint8_t* step = step_.data();
#if PE_VISIBILITY_AVX2
  if (kLanes > 1 && g_vector_march.load(std::memory_order_relaxed) && HasAvx2() &&
      pw * static_cast<std::size_t>(height_ + 2) <= kMaxAvx2Cells) {
    const MarchGrid grid{step, static_cast<int>(pw), gx, gy, max_t, res_m_, max_range_m};
    return MarchAvx2<kBounded>(grid, rays, n, out, cap_m.data(), unfinished_cap, bounds);
  }
#endif
  std::array<double, kLanes> t;
  std::array<std::size_t, kLanes> ray;  // n: idle
  RayOrder order(n, kBounded);
  int active = 0;
  for (int k = 0; k < kLanes; ++k) {
    t[k] = 0.0;
    ray[k] = order.Next();
    if (ray[k] < n) ++active;
  }
  while (active > 0) {
    for (int k = 0; k < kLanes; ++k) {
      if (ray[k] == n) continue;
      std::uint8_t code;
      const double next_t = MarchStep(rays[ray[k]], gx, gy, t[k], step, pw, code);
      if (code != kBlockedCode && next_t <= max_t) {
        t[k] = next_t;
        continue;
      }
      const double length = code == kBlockedCode ? std::min(t[k], max_t) * res_m_ : max_range_m;
      out[ray[k]] = length;
      if constexpr (kBounded) {
        done_sum += length;
        unfinished_cap -= cap_m[ray[k]];
        if (done_sum + unfinished_cap <= bounds.above || done_sum >= bounds.below) {
          return false;
        }
        order.Finished(ray[k], cap_m[ray[k]] - length);
      }
      t[k] = 0.0;
      ray[k] = order.Next();
      if (ray[k] == n) --active;
    }
  }
  return true;
}

double VisibilityField::CastRay(const Vec2& origin, const Vec2& dir, double max_range_m) const {
  assert(!empty());
  const RayTable table(std::span<const Vec2>(&dir, 1));
  double out = 0.0;
  March<1, false>(origin, table.rays().data(), 1, max_range_m, &out, {});
  return out;
}

void VisibilityField::CastRays(const Vec2& origin, std::span<const Vec2> dirs, double max_range_m,
                               std::span<double> out) const {
  CastRays(origin, RayTable(dirs), max_range_m, out);
}

void VisibilityField::CastRays(const Vec2& origin, const RayTable& table, double max_range_m,
                               std::span<double> out) const {
  assert(!empty() && out.size() >= table.size());
  March<8, false>(origin, table.rays().data(), table.size(), max_range_m, out.data(), {});
}

double VisibilityField::Score(const Vec2& p, const RayTable& table, double max_range_m) const {
  return *BoundedScore(p, table, max_range_m, {});
}

std::optional<double> VisibilityField::BoundedScore(const Vec2& p, const RayTable& table,
                                                    double max_range_m, ScoreBounds bounds) const {
  // Lengths are summed in ray order after marching, so that a score does not depend on the bounds.
  constexpr std::size_t kChunk = kMaxBoundedRays;
  std::array<double, kChunk> lengths;
  double sum = 0.0;
  const std::vector<RayConst>& rays = table.rays();
  const bool bounded = bounds.above > -std::numeric_limits<double>::infinity() ||
                       bounds.below < std::numeric_limits<double>::infinity();
  // The slack [m] covers the rounding of sums taken in another order (the march's running sums
  // take the rays in the order they finish): sums of at most n terms of at most max_range_m each
  // (and bounds that matter are within that much of them) round by less than n * epsilon times
  // a few times n * max_range_m.
  const double n_rays = static_cast<double>(rays.size());
  const double slack =
      1e-9 + 12.0 * n_rays * std::numeric_limits<double>::epsilon() * n_rays * max_range_m;
  for (std::size_t i = 0; i < rays.size(); i += kChunk) {
    const std::size_t m = std::min(kChunk, rays.size() - i);
    if (bounded) {
      // What the rays after this chunk can add (at most max_range_m each), and what came before.
      const double later = static_cast<double>(rays.size() - i - m) * max_range_m;
      const ScoreBounds chunk{bounds.above - sum - later - slack, bounds.below - sum + slack};
      if (!March<8, true>(p, rays.data() + i, m, max_range_m, lengths.data(), chunk)) {
        return std::nullopt;
      }
    } else {
      March<8, false>(p, rays.data() + i, m, max_range_m, lengths.data(), {});
    }
    for (std::size_t j = 0; j < m; ++j) sum += lengths[j];
  }
  return sum;
}

double VisibilityField::Score(const Vec2& p, std::span<const Vec2> dirs, double max_range_m) const {
  return Score(p, RayTable(dirs), max_range_m);
}

double VisibilityField::Score(const Vec2& p, int rays, double max_range_m) const {
  return Score(p, RayTable(RayDirections(rays)), max_range_m);
}

bool VisibilityField::LineOfSight(const Vec2& a, const Vec2& b) const {
  const Vec2 ab = b - a;
  const double len = ab.norm();
  if (len == 0.0) {
    const CellIndex c = CellOf(a);
    return !Blocked(c.x, c.y);
  }
  return CastRay(a, ab / len, len) >= len;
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

namespace {

// The best seed by `maximise` (else minimise); ties go to the seed drawn first. Seeds that cannot
// beat the best so far are given up part way: exact, the same choice and score as scoring every
// seed in full. Seeds are scored in order of clearance (open seeds first when maximising), which
// tends to find a strong seed early and give up on more of the rest.
std::optional<VisibilityChoice> BestOf(const VisibilityField& field, std::span<const Vec2> seeds,
                                       const SeedSettings& settings, bool maximise,
                                       const SeedBonus& bonus = {}) {
  if (seeds.empty()) return std::nullopt;
  // The directions of the last ray count (the same for every choice of an agent).
  thread_local RayTable table;
  if (table.size() != static_cast<std::size_t>(settings.rays)) {
    table = RayTable(RayDirections(settings.rays));
  }
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const double c = field.ClearanceM(seeds[i]);
    order.emplace_back(maximise ? -c : c, i);
  }
  std::sort(order.begin(), order.end());
  std::optional<VisibilityChoice> best;
  std::size_t best_index = 0;
  for (const auto& [key, i] : order) {
    const double extra = bonus ? bonus(seeds[i]) : 0.0;
    ScoreBounds bounds;
    if (best) (maximise ? bounds.above : bounds.below) = best->score - extra;
    const std::optional<double> rays_sum =
        field.BoundedScore(seeds[i], table, settings.max_range_m, bounds);
    if (!rays_sum) continue;
    const std::optional<double> score = bonus ? *rays_sum + extra : *rays_sum;
    const bool wins = !best || (maximise ? *score > best->score : *score < best->score) ||
                      (*score == best->score && i < best_index);
    if (wins) {
      best = VisibilityChoice{seeds[i], *score};
      best_index = i;
    }
  }
  return best;
}

}  // namespace

std::optional<VisibilityChoice> MaxVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng) {
  const std::vector<Vec2> seeds = candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, /*maximise=*/true);
}

std::optional<VisibilityChoice> MaxVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng,
                                              const SeedBonus& bonus) {
  const std::vector<Vec2> seeds = candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, /*maximise=*/true, bonus);
}

std::optional<VisibilityChoice> MinVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng,
                                              const Vec2& centre, double radius_m) {
  const std::vector<Vec2> seeds = radius_m > 0.0
                                      ? candidates.InDisc(centre, radius_m, settings.num_seeds, rng)
                                      : candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, /*maximise=*/false);
}

}  // namespace pe::behaviour
