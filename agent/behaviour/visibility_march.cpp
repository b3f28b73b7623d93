#include "agent/behaviour/visibility.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

#include "agent/behaviour/visibility_step_codes.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#define PE_VISIBILITY_AVX2 1
#include <immintrin.h>
#else
#define PE_VISIBILITY_AVX2 0
#endif

// Ray casting on a VisibilityField: the per-direction constants (RayTable), the march (scalar, and
// AVX2 where this build and CPU have it, chosen at run time per field: vector_march()), and what is
// built on it: CastRay, CastRays, Score, BoundedScore, LineOfSight. The AVX2 functions carry
// target("avx2") attributes, so the file needs no special compile flags. The field itself is built
// in visibility_field.cpp.

namespace pe::behaviour {

using step_codes::kBlockedCode;
using step_codes::kFineCodes;
using step_codes::StepCellsOf;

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

struct StepTable {
  std::array<double, 256> cells{};
  constexpr StepTable() {
    for (int k = 1; k < 256; ++k) cells[static_cast<std::size_t>(k)] = StepCellsOf(k);
  }
};
constexpr StepTable kStepTable;
// Rays per bounded march (BoundedScore marches in chunks of this many).
constexpr std::size_t kMaxBoundedRays = 256;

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
  if (kLanes > 1 && vector_march_ && HasAvx2() &&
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

}  // namespace pe::behaviour
