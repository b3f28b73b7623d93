#include "agent/behaviour/visibility.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>

namespace pe::behaviour {

namespace {

constexpr double kSqrt2 = 1.41421356237309515;
// Step margin: sqrt(2) plus room for the float rounding of the stored distances.
constexpr double kStepMargin = kSqrt2 + 1e-3;
// Safe step codes: 0 = blocking cell; k >= 1: from anywhere in the cell a step of
// (k - 1) / kCodesPerCell cells meets no blocking cell (capped at 254 / kCodesPerCell).
constexpr std::uint8_t kBlockedCode = 0;
constexpr double kCodesPerCell = 4.0;
double StepCells(std::uint8_t code) { return (code - 1) * (1.0 / kCodesPerCell); }
// Sphere tracing takes a step when it is at least 1 cell long, and goes back to it from
// cell-by-cell traversal when a cell allows 2 cells.
constexpr std::uint8_t kMinSphereCode = static_cast<std::uint8_t>(1 + 1 * kCodesPerCell);
constexpr std::uint8_t kLeaveDdaCode = static_cast<std::uint8_t>(1 + 2 * kCodesPerCell);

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

std::uint64_t OccupancyFingerprint(const OccupancyGrid& belief) {
  // FNV-1a over the indices of occupied cells, plus the size.
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint64_t v) {
    for (int b = 0; b < 8; ++b) {
      h ^= (v >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  mix(static_cast<std::uint64_t>(belief.width()));
  mix(static_cast<std::uint64_t>(belief.height()));
  const auto& cells = belief.cells();
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] == Cell::kOccupied) mix(i);
  }
  return h;
}

void VisibilityField::Build(const OccupancyGrid& belief) {
  width_ = belief.width();
  height_ = belief.height();
  res_m_ = belief.resolution_m();
  origin_ = belief.origin();
  fingerprint_ = OccupancyFingerprint(belief);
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
    for (int ix = 0; ix < pw; ++ix) dist_[row + ix] = static_cast<float>(std::sqrt(d[ix]));
  }
  // Byte codes of the safe step for ray marching: small enough to stay in the cache.
  step_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (dist_[i] == 0.0f) {
      step_[i] = kBlockedCode;
      continue;
    }
    const double safe = std::max(0.0, dist_[i] - kStepMargin);
    step_[i] = static_cast<std::uint8_t>(std::min(255.0, 1.0 + std::floor(safe * kCodesPerCell)));
  }
}

namespace {

// A point on a cell boundary belongs to the cell the ray enters (as in the exact traversal):
// positions are shifted this far along the direction's signs before flooring [cells].
constexpr double kBoundaryBias = 1e-9;

// One ray being marched, in cells of the padded grid.
struct Lane {
  double t = 0.0;  // distance along the ray [cells]
  double dx = 0.0, dy = 0.0;
  double inv_x = 0.0, inv_y = 0.0;  // 1 / |dx|, 1 / |dy| (huge for 0)
  bool pos_x = false, pos_y = false;
  double bias_x = 0.0, bias_y = 0.0;  // +-kBoundaryBias, the sign of the direction
};

Lane MakeLane(const Vec2& dir) {
  constexpr double kHuge = 1e300;
  Lane l;
  l.dx = dir.x();
  l.dy = dir.y();
  l.inv_x = l.dx != 0.0 ? 1.0 / std::abs(l.dx) : kHuge;
  l.inv_y = l.dy != 0.0 ? 1.0 / std::abs(l.dy) : kHuge;
  // A zero component keeps to the cell above / right of a grid line, as the exact traversal.
  l.pos_x = l.dx >= 0.0;
  l.pos_y = l.dy >= 0.0;
  l.bias_x = l.pos_x ? kBoundaryBias : -kBoundaryBias;
  l.bias_y = l.pos_y ? kBoundaryBias : -kBoundaryBias;
  return l;
}

}  // namespace

// Ray marching: from the current point, step by the larger of two safe steps: the cell's
// sphere-tracing bound (no blocking cell within it) and the distance to the cell's exit (the cell
// itself is free). Near walls this is the exact cell-by-cell traversal, in the open it leaps.
// The step is computed the same way every time, so several rays interleave without branches.
template <int kLanes>
void VisibilityField::March(const Vec2& origin, std::span<const Vec2> dirs, double max_range_m,
                            double* out) const {
  const double inv_res = 1.0 / res_m_;
  const double gx = (origin.x() - origin_.x()) * inv_res + 1.0;
  const double gy = (origin.y() - origin_.y()) * inv_res + 1.0;
  const double max_t = max_range_m * inv_res;
  const std::size_t pw = static_cast<std::size_t>(width_) + 2;
  const double pw_d = static_cast<double>(width_ + 2);
  const double ph_d = static_cast<double>(height_ + 2);
  const std::uint8_t* step = step_.data();
  const std::size_t n = dirs.size();
  if (!(gx >= 0.0 && gy >= 0.0 && gx < pw_d && gy < ph_d)) {
    for (std::size_t i = 0; i < n; ++i) out[i] = 0.0;
    return;
  }
  std::array<Lane, kLanes> lanes;
  std::array<std::size_t, kLanes> ray;
  std::size_t next = 0;
  int active = 0;
  for (int k = 0; k < kLanes; ++k) {
    if (next < n) {
      lanes[k] = MakeLane(dirs[next]);
      ray[k] = next++;
      ++active;
    } else {
      ray[k] = n;  // idle
    }
  }
  while (active > 0) {
    for (int k = 0; k < kLanes; ++k) {
      if (ray[k] == n) continue;
      Lane& l = lanes[k];
      const double px = gx + l.t * l.dx;
      const double py = gy + l.t * l.dy;
      const double qx = px + l.bias_x;
      const double qy = py + l.bias_y;
      bool done = false;
      double result = 0.0;
      if (qx < 0.0 || qy < 0.0 || qx >= pw_d || qy >= ph_d) {
        done = true;  // only through the blocking ring, so at its edge
        result = std::min(l.t, max_t) * res_m_;
      } else {
        const int ix = static_cast<int>(qx);  // floor: qx, qy >= 0
        const int iy = static_cast<int>(qy);
        const std::uint8_t code = step[static_cast<std::size_t>(iy) * pw + ix];
        if (code == kBlockedCode) {
          done = true;
          result = std::min(l.t, max_t) * res_m_;
        } else {
          // Distance to the cell's exit: at least kBoundaryBias, so every step makes progress.
          const double exit_x = (l.pos_x ? (ix + 1 - px) : (px - ix)) * l.inv_x;
          const double exit_y = (l.pos_y ? (iy + 1 - py) : (py - iy)) * l.inv_y;
          l.t += std::max(StepCells(code), std::min(exit_x, exit_y));
          if (l.t > max_t) {
            done = true;
            result = max_range_m;
          }
        }
      }
      if (done) {
        out[ray[k]] = result;
        if (next < n) {
          lanes[k] = MakeLane(dirs[next]);
          ray[k] = next++;
        } else {
          ray[k] = n;
          --active;
        }
      }
    }
  }
}

double VisibilityField::CastRay(const Vec2& origin, const Vec2& dir, double max_range_m) const {
  assert(!empty());
  double out = 0.0;
  March<1>(origin, std::span<const Vec2>(&dir, 1), max_range_m, &out);
  return out;
}

void VisibilityField::CastRays(const Vec2& origin, std::span<const Vec2> dirs, double max_range_m,
                               std::span<double> out) const {
  assert(!empty() && out.size() >= dirs.size());
  March<8>(origin, dirs, max_range_m, out.data());
}

double VisibilityField::Score(const Vec2& p, std::span<const Vec2> dirs, double max_range_m) const {
  constexpr std::size_t kChunk = 256;
  std::array<double, kChunk> lengths;
  double sum = 0.0;
  for (std::size_t i = 0; i < dirs.size(); i += kChunk) {
    const std::size_t m = std::min(kChunk, dirs.size() - i);
    CastRays(p, dirs.subspan(i, m), max_range_m, std::span<double>(lengths.data(), m));
    for (std::size_t j = 0; j < m; ++j) sum += lengths[j];
  }
  return sum;
}

double VisibilityField::Score(const Vec2& p, int rays, double max_range_m) const {
  return Score(p, RayDirections(rays), max_range_m);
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

std::vector<std::uint8_t> VisibilityField::ClearMask(double clearance_m) const {
  // ClearanceM >= c  <=>  centre distance >= c / res + sqrt(2) / 2 (and the cell not blocking).
  const float need = static_cast<float>(std::max(clearance_m / res_m_ + 0.5 * kSqrt2, 1e-6));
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
  const auto index = [this](int ix, int iy) {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(ix);
  };
  const std::vector<std::uint8_t> clear = field.ClearMask(passage_clearance_m);
  const auto passable = [&](int ix, int iy) { return clear[index(ix, iy)] != 0; };
  std::vector<CellIndex> queue;
  const auto push = [&](int ix, int iy) {
    if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_) return;
    if (reach_[index(ix, iy)] || !passable(ix, iy)) return;
    reach_[index(ix, iy)] = 1;
    queue.push_back({ix, iy});
  };
  const double res = field.resolution_m();
  const int r_cells = static_cast<int>(std::ceil(start_radius_m / res));
  const CellIndex sc = field.CellOf(start);
  const int sx = sc.x;
  const int sy = sc.y;
  if (passable(sx, sy)) {
    push(sx, sy);
  } else {
    for (int iy = sy - r_cells; iy <= sy + r_cells; ++iy) {
      for (int ix = sx - r_cells; ix <= sx + r_cells; ++ix) {
        const double ddx = (ix - sx) * res;
        const double ddy = (iy - sy) * res;
        if (ddx * ddx + ddy * ddy <= start_radius_m * start_radius_m) push(ix, iy);
      }
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const CellIndex c = queue[head];
    push(c.x + 1, c.y);
    push(c.x - 1, c.y);
    push(c.x, c.y + 1);
    push(c.x, c.y - 1);
  }
  count_ = queue.size();
}

SeedCandidates::SeedCandidates(const VisibilityField& field, const ReachableSet& reach,
                               double seed_clearance_m)
    : field_(&field) {
  const int w = field.width();
  const int h = field.height();
  is_candidate_ = field.ClearMask(seed_clearance_m);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      std::uint8_t& c = is_candidate_[static_cast<std::size_t>(iy) * w + ix];
      c = c && reach.Reachable(ix, iy) ? 1 : 0;
      if (c) cells_.push_back({ix, iy});
    }
  }
}

bool SeedCandidates::Contains(const Vec2& p) const {
  const CellIndex c = field_->CellOf(p);
  if (c.x < 0 || c.y < 0 || c.x >= field_->width() || c.y >= field_->height()) return false;
  return is_candidate_[static_cast<std::size_t>(c.y) * field_->width() + c.x] != 0;
}

std::vector<Vec2> SeedCandidates::Uniform(int n, std::mt19937_64& rng) const {
  std::vector<Vec2> seeds;
  if (cells_.empty()) return seeds;
  std::uniform_int_distribution<std::size_t> pick(0, cells_.size() - 1);
  seeds.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const CellIndex c = cells_[pick(rng)];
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

template <typename Better>
std::optional<VisibilityChoice> BestOf(const VisibilityField& field, std::span<const Vec2> seeds,
                                       const SeedSettings& settings, Better better) {
  if (seeds.empty()) return std::nullopt;
  const std::vector<Vec2> dirs = RayDirections(settings.rays);
  std::optional<VisibilityChoice> best;
  for (const Vec2& seed : seeds) {
    const double score = field.Score(seed, dirs, settings.max_range_m);
    if (!best || better(score, best->score)) best = VisibilityChoice{seed, score};
  }
  return best;
}

}  // namespace

std::optional<VisibilityChoice> MaxVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng) {
  const std::vector<Vec2> seeds = candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, [](double a, double b) { return a > b; });
}

std::optional<VisibilityChoice> MinVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng,
                                              const Vec2& centre, double radius_m) {
  const std::vector<Vec2> seeds = radius_m > 0.0
                                      ? candidates.InDisc(centre, radius_m, settings.num_seeds, rng)
                                      : candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, [](double a, double b) { return a < b; });
}

WatchPoints MakeWatchPoints(const VisibilityField& field, const Vec2& last_sighting,
                            std::span<const Vec2> predicted, const SmartSeedingSettings& smart) {
  WatchPoints w;
  const auto add = [&](const Vec2& p, double weight) {
    const CellIndex c = field.CellOf(p);
    if (field.Blocked(c.x, c.y)) return;
    w.points.push_back(p);
    w.weights.push_back(weight);
  };
  add(last_sighting, 1.0);
  for (const Vec2& p : predicted) add(p, 2.0);
  for (int k = 0; k < smart.ring_points; ++k) {
    const double a = 2.0 * kPi * k / smart.ring_points;
    add(last_sighting + smart.ring_radius_m * Vec2(std::cos(a), std::sin(a)), 1.0);
  }
  return w;
}

double SmartSeedingScore(const VisibilityField& field, const Vec2& seed,
                         std::span<const Vec2> watch_points, std::span<const double> weights,
                         const SeedSettings& settings) {
  assert(watch_points.size() == weights.size());
  double seen = 0.0;
  for (std::size_t i = 0; i < watch_points.size(); ++i) {
    const Vec2 to = watch_points[i] - seed;
    const double len = to.norm();
    if (len > settings.max_range_m) continue;
    if (field.LineOfSight(seed, watch_points[i])) seen += weights[i];
  }
  const double openness = field.Score(seed, settings.rays, settings.max_range_m) /
                          (settings.rays * settings.max_range_m);
  // openness <= 1; scaled below 1 so that it only breaks ties between equal watch-point counts.
  return seen + 0.999 * openness;
}

std::optional<VisibilityChoice> SmartSeeding(
    const VisibilityField& field, const SeedCandidates& candidates, const Vec2& last_sighting,
    std::span<const Vec2> predicted, const SeedSettings& settings,
    const SmartSeedingSettings& smart, std::mt19937_64& rng) {
  const std::vector<Vec2> seeds =
      candidates.InDisc(last_sighting, smart.radius_m, smart.num_seeds, rng);
  if (seeds.empty()) return std::nullopt;
  const WatchPoints watch = MakeWatchPoints(field, last_sighting, predicted, smart);
  std::optional<VisibilityChoice> best;
  for (const Vec2& seed : seeds) {
    const double score = SmartSeedingScore(field, seed, watch.points, watch.weights, settings);
    if (!best || score > best->score) best = VisibilityChoice{seed, score};
  }
  return best;
}

}  // namespace pe::behaviour
