#pragma once
// Visibility on a belief map (paper IV-A, Algorithm 3), shared by both agents: the pursuer goes to
// the most visible reachable point (explore) or to the point from which the last-seen evader's
// surroundings are most visible (smart seeding, smart_seeding.hpp); the evader hides at the least
// visible one (evade, hiding.hpp).
//
// Unknown cells are transparent: only kOccupied cells and the map's outside block a ray, so an
// unexplored region looks the most visible and the pursuer explores it.
//
// The implementation, by job: visibility_field.cpp builds and updates VisibilityField's distance
// field (and answers clearance queries), visibility_march.cpp marches rays on it (RayTable,
// CastRay, Score, LineOfSight; scalar and AVX2), visibility_seeds.cpp places seeds (ReachableSet,
// SeedCandidates) and visibility.cpp chooses among them (Algorithm 3: MaxVisibility,
// MinVisibility).

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::behaviour {

// Sum of the lengths of `rays` rays cast from p at angles 2*pi*k/rays (k = 0..rays-1), each cut at
// max_range_m or at the first blocking cell (exact CastRay). The reference definition of the score;
// for many seeds use VisibilityField::Score, which gives the same numbers much faster.
double VisibilityScore(const OccupancyGrid& belief, Vec2 p, int rays, double max_range_m);

// True when this build and CPU have the vector march (AVX2, on x86-64 CPUs that have it); a field
// uses it where vector_march() allows.
bool VectorMarchAvailable();

// Per-direction constants of ray marching, computed once for a set of directions and shared by
// every origin (a seed choice casts the same 180 directions from 256 seeds).
struct RayConst {
  double dx = 0.0, dy = 0.0;  // unit direction
  double sinv_x = 0.0,
         sinv_y = 0.0;              // +-1 / |dx|, +-1 / |dy| with the direction's sign (huge for 0)
  double off_x = 0.0, off_y = 0.0;  // 1 when the component is >= 0, else 0 (the cell's exit side)
  double bias_x = 0.0, bias_y = 0.0;  // boundary tie-break, the direction's sign [cells]
};
// Score bounds: scoring may stop once the score is surely <= above or surely >= below.
struct ScoreBounds {
  double above = -std::numeric_limits<double>::infinity();
  double below = std::numeric_limits<double>::infinity();
};

class RayTable {
 public:
  RayTable() = default;
  explicit RayTable(std::span<const Vec2> dirs);
  std::size_t size() const { return rays_.size(); }
  const std::vector<RayConst>& rays() const { return rays_; }

 private:
  std::vector<RayConst> rays_;
};

// A distance field over a belief map, for fast ray casting by sphere tracing and for clearance.
// Build cost is linear in the cells (an exact Euclidean distance transform); Update brings it up
// to date incrementally when cells only became occupied (the usual case while mapping). Distances
// are exact up to a cap of about 97 cells and clamped there (nothing needs more). It keeps no
// reference to the grid.
//
// A near field (Near) keeps distances only as far as a clearance test needs. It answers the same
// (rays with shorter steps), and a new wall lowers distances only that far around it, which is
// most of the cost of keeping a full field up to date while mapping.
class VisibilityField {
 public:
  // Update rebuilds instead of updating locally beyond this many new occupied cells.
  static constexpr std::size_t kMaxIncrementalCells = 4000;

  VisibilityField() = default;
  explicit VisibilityField(const OccupancyGrid& belief) { Build(belief); }
  // An empty near field: exact distances enough for ClearanceM tests up to max_clearance_m.
  static VisibilityField Near(double max_clearance_m);
  void Build(const OccupancyGrid& belief);
  // Build from a full field of the same belief (cheaper than a distance transform); for a near
  // field.
  void BuildFrom(const VisibilityField& full);
  // Brings the field up to date with `belief` (same size, resolution and origin: locally, by a
  // brushfire from the new occupied cells; a cleared cell or another geometry: Build). Returns
  // true when the occupied cells changed. Costs one pass over the cells plus the changed region.
  bool Update(const OccupancyGrid& belief);
  // Marks cells (belief coordinates) occupied and updates the distances around them; cells off
  // the map or already blocking are skipped.
  void AddBlocked(std::span<const CellIndex> cells);

  bool empty() const { return width_ == 0; }
  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return res_m_; }
  // Hash of the occupied cells the field was built from (see OccupancyFingerprint).
  std::uint64_t fingerprint() const { return fingerprint_; }
  // Bumped by every Build and by every Update or AddBlocked that changed something.
  std::uint64_t generation() const { return generation_; }
  // Whether this field's marches may use the CPU's vector instructions where VectorMarchAvailable()
  // (the same lengths bit for bit as the scalar march). On by default; off for tests and benchmarks
  // of the scalar march. Build, Update and BuildFrom keep it; a copy has the original's.
  bool vector_march() const { return vector_march_; }
  void set_vector_march(bool enabled) { vector_march_ = enabled; }
  // True when the last change was local (a brushfire, not a Build); lowered() then holds every
  // cell whose distance it lowered (belief coordinates, with repeats), so that what was derived
  // from the previous generation can be brought up to date instead of redone.
  bool last_change_local() const { return last_change_local_; }
  // The fingerprint before the last local change: what it was applied to.
  std::uint64_t previous_fingerprint() const { return previous_fingerprint_; }
  std::span<const CellIndex> lowered() const { return lowered_; }

  // Same result as pe::CastRay on the grid it was built from (to floating-point rounding): the
  // distance along the unit vector dir to the first blocking cell, or max_range_m.
  double CastRay(const Vec2& origin, const Vec2& dir, double max_range_m) const;
  // CastRay for many directions from one origin (interleaved: several times faster).
  void CastRays(const Vec2& origin, std::span<const Vec2> dirs, double max_range_m,
                std::span<double> out) const;
  void CastRays(const Vec2& origin, const RayTable& table, double max_range_m,
                std::span<double> out) const;
  // Sum of ray lengths, as VisibilityScore.
  double Score(const Vec2& p, int rays, double max_range_m) const;
  // Score with precomputed unit directions (see RayDirections).
  double Score(const Vec2& p, std::span<const Vec2> dirs, double max_range_m) const;
  // Score with a precomputed table (the fastest: no per-ray set-up).
  double Score(const Vec2& p, const RayTable& table, double max_range_m) const;
  // Score, or nullopt as soon as it is sure to be <= bounds.above or >= bounds.below (a seed that
  // cannot beat the best so far). A returned score equals Score's bit for bit.
  std::optional<double> BoundedScore(const Vec2& p, const RayTable& table, double max_range_m,
                                     ScoreBounds bounds) const;
  // True when nothing blocks the segment a-b (unknown is transparent).
  bool LineOfSight(const Vec2& a, const Vec2& b) const;

  CellIndex CellOf(const Vec2& p) const {
    return {static_cast<int>(std::floor((p.x() - origin_.x()) / res_m_)),
            static_cast<int>(std::floor((p.y() - origin_.y()) / res_m_))};
  }
  Vec2 CellCentre(int ix, int iy) const {
    return {origin_.x() + (ix + 0.5) * res_m_, origin_.y() + (iy + 0.5) * res_m_};
  }
  // Occupied or outside the map.
  bool Blocked(int ix, int iy) const {
    return ix < 0 || iy < 0 || ix >= width_ || iy >= height_ || CentreDistance(ix, iy) == 0.0f;
  }

  // Lower bound of the distance from the centre of cell (ix, iy) to the nearest blocking cell
  // [m]; 0 for a blocking cell.
  double ClearanceM(int ix, int iy) const;
  double ClearanceM(const Vec2& p) const;
  // Per cell (row-major, width x height): 1 where ClearanceM >= clearance_m.
  std::vector<std::uint8_t> ClearMask(double clearance_m) const;
  // ClearanceM(ix, iy) >= clearance_m for a cell on the map (ClearMask's test).
  bool HasClearance(int ix, int iy, double clearance_m) const {
    return CentreDistance(ix, iy) >= ClearNeedCells(clearance_m);
  }

 private:
  // AddBlocked that gives up (returning false, the field half updated) after max_visits cells.
  bool AddBlockedWithin(std::span<const CellIndex> cells, std::size_t max_visits);
  // Marches n rays; with kBounded, returns false (out partly filled) once the sum of the n
  // lengths is sure to be <= bounds.above or >= bounds.below.
  template <int kLanes, bool kBounded>
  bool March(const Vec2& origin, const RayConst* rays, std::size_t n, double max_range_m,
             double* out, ScoreBounds bounds) const;

  void SetCap();
  // The centre distance [cells] at and above which a cell has clearance_m.
  float ClearNeedCells(double clearance_m) const;
  // Distance (in cells) from a cell centre to the nearest blocking cell centre, with the map's
  // outside counted as blocking; indexed on a grid padded by one cell on each side.
  float CentreDistance(int ix, int iy) const {
    return dist_[static_cast<std::size_t>(iy + 1) * static_cast<std::size_t>(width_ + 2) +
                 static_cast<std::size_t>(ix + 1)];
  }

  int width_ = 0;
  int height_ = 0;
  double res_m_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  std::vector<float> dist_;
  // Padded; safe ray-marching step codes (see visibility_step_codes.hpp).
  std::vector<std::uint8_t> step_;
  // Near fields: distances are clamped at the cap this clearance needs [m]; 0: the full cap.
  double near_clearance_m_ = 0.0;
  float cap_cells_ = 0.0f;  // set by Build and BuildFrom
  std::uint64_t fingerprint_ = 0;
  std::uint64_t generation_ = 0;
  bool last_change_local_ = false;
  bool vector_march_ = true;
  std::uint64_t previous_fingerprint_ = 0;
  std::vector<CellIndex> lowered_;
};

// Hash of which cells are occupied (free/unknown do not matter for visibility): a cheap test of
// whether a field built earlier is still current. A sum over the occupied cells' hashes, so that
// VisibilityField::AddBlocked keeps it current without a pass over the map.
std::uint64_t OccupancyFingerprint(const OccupancyGrid& belief);

// Unit vectors at angles 2*pi*k/rays.
std::vector<Vec2> RayDirections(int rays);

// Where the robot can go on its belief map (unknown counts as free): cells whose clearance is at
// least passage_clearance_m, 4-connected to the robot's cell. When the robot's own cell is below
// that clearance (it stands close to a wall), the fill starts from every passable cell within
// start_radius_m of it.
class ReachableSet {
 public:
  ReachableSet() = default;
  ReachableSet(const VisibilityField& field, const Vec2& start, double passage_clearance_m,
               double start_radius_m);

  bool Reachable(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < width_ && iy < height_ &&
           reach_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
                  static_cast<std::size_t>(ix)] != 0;
  }
  std::size_t count() const { return count_; }
  // Per cell (row-major, width x height): 1 where reachable.
  const std::vector<std::uint8_t>& cells() const { return reach_; }

  // Brings a set filled from the robot's own cell up to date with a local change of `field`
  // (field.lowered(), which must be the one change since the set was made). The cells that lost
  // their passage clearance drop out; the set is still one component when the cells next to
  // them are still connected to each other (every old path through a lost cell then has a
  // detour), which a fill within a window around them checks. Returns false when it cannot show
  // that (a new wall may have cut the set): then the set is not valid and needs a fresh fill.
  bool Shrink(const VisibilityField& field, double passage_clearance_m);

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> reach_;
  std::size_t count_ = 0;
};

// Settings of seed placement and scoring. Lengths in metres.
struct SeedSettings {
  int num_seeds = 256;                        // [1, 4096] seeds per choice
  int rays = 180;                             // [4, 3600] rays per seed (vision: 180 rays)
  double max_range_m = 240 * kMetresPerInch;  // (0, 100] ray length cap (vision range 240 in)
  // (0, 2] a seed's clearance, so that the robot fits there in any heading: the triangle's
  // circumradius (12 in for the 18 x 12 in robot).
  double seed_clearance_m = 12 * kMetresPerInch;
  // (0, 2] clearance for passing between cells: half the base (6 in), so gaps narrower than the
  // robot's 12 in base are traps.
  double passage_clearance_m = 6 * kMetresPerInch;
  // (0, 5] where the reachability fill starts when the robot's own cell is tight.
  double start_radius_m = 12 * kMetresPerInch;
};

// All cells where a seed may go: reachable and with at least seed_clearance_m of clearance.
class SeedCandidates {
 public:
  SeedCandidates(const VisibilityField& field, const ReachableSet& reach, double seed_clearance_m);

  bool empty() const { return size() == 0; }
  std::size_t size() const { return row_start_.empty() ? 0 : row_start_.back(); }
  bool Contains(const Vec2& p) const;
  // After reach.Shrink for the same change of `field`: drops the cells that left the reachable
  // set or lost the seed clearance (all of them are in field.lowered()).
  void Shrink(const VisibilityField& field, const ReachableSet& reach, double seed_clearance_m);

  // n seeds drawn uniformly (with replacement) over all candidate cells; seeds are cell centres.
  std::vector<Vec2> Uniform(int n, std::mt19937_64& rng) const;
  // n seeds drawn uniformly over the candidate cells whose centre lies within radius_m of centre
  // (the smart-seeding pattern); all of them when there are at most n; empty when there is none.
  std::vector<Vec2> InDisc(const Vec2& centre, double radius_m, int n, std::mt19937_64& rng) const;

 private:
  const VisibilityField* field_;
  std::vector<std::uint8_t> is_candidate_;
  std::vector<std::size_t> row_start_;  // candidates before each row (height + 1 entries)

  // The k-th candidate cell in row-major order.
  CellIndex Nth(std::size_t k) const;
};

struct VisibilityChoice {
  Vec2 point = Vec2::Zero();
  double score = 0.0;  // [m] sum of ray lengths (smart seeding: see SmartSeedingScore)
};

// Algorithm 3: n seeds uniformly over the candidates; the one with the largest sum of ray lengths.
// nullopt when there is no candidate cell.
std::optional<VisibilityChoice> MaxVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng);
// Algorithm 3 with a per-seed bonus added to the sum of ray lengths (the pursuer's unknown-area
// term): the same seeds, the same tie rule (the seed drawn first), the same result as scoring each
// seed in full as Score(...) + bonus(seed).
using SeedBonus = std::function<double(const Vec2&)>;
std::optional<VisibilityChoice> MaxVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng,
                                              const SeedBonus& bonus);
// The evader's evade: the same seeds, the least visible one. When radius_m > 0 only seeds within
// radius_m of centre are drawn.
std::optional<VisibilityChoice> MinVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng,
                                              const Vec2& centre = Vec2::Zero(),
                                              double radius_m = 0.0);

}  // namespace pe::behaviour
