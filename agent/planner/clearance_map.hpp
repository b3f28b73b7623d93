#pragma once
// Distance from every cell centre to the nearest occupied cell (or the map border), capped at a
// radius, kept up to date incrementally as the belief map changes. Unknown cells count as free
// (paper IV-A). Marking a cell occupied touches only the cells within the cap radius, so the
// mapping task's few new cells per tick cost a few hundred cell updates each, never a full
// distance transform.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "common/grid.hpp"

namespace pe::planner {

class ClearanceMap {
 public:
  // need_m: the largest clearance a query needs; distances are capped a cell beyond it.
  // band_m: a cell is flagged "band blocked" when some point of it may lie closer than band_m to
  // an obstacle (centre clearance < band_m + half the cell's diagonal).
  ClearanceMap(double need_m, double band_m);

  // Full rebuild from the grid (first use, or after a change that was not notified).
  void Rebuild(const OccupancyGrid& grid);
  // Cells that became occupied in the grid (cheap: one disc stamp per cell).
  void MarkOccupied(std::span<const CellIndex> cells);
  // Cells that stopped being occupied; recomputes their neighbourhood from `grid`.
  void MarkFreed(const OccupancyGrid& grid, std::span<const CellIndex> cells);

  bool built() const { return width_ > 0; }
  bool Matches(const OccupancyGrid& grid) const;
  // Bumped by every change: caches keyed on it go stale.
  std::uint64_t version() const { return version_; }
  // True when no change after `version` touched a cell of the box [lo, hi] (clearance, band flag
  // or occupancy), so that a cache entry computed from those cells at `version` still holds.
  // Only the last kChangeLog changes are remembered; older entries are stale.
  bool UnchangedSince(std::uint64_t version, const CellIndex& lo, const CellIndex& hi) const;
  static constexpr std::size_t kChangeLog = 64;

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution_m() const { return res_; }
  const Vec2& origin() const { return origin_; }
  double cap_m() const { return cap_m_; }
  double band_m() const { return band_m_; }

  bool InBounds(int ix, int iy) const { return ix >= 0 && iy >= 0 && ix < width_ && iy < height_; }
  // Distance from the centre of the cell to the nearest occupied cell's square (0 when occupied,
  // 0 outside the map).
  float CentreClearance(int ix, int iy) const {
    return InBounds(ix, iy) ? clear_[Idx(ix, iy)] : 0.0f;
  }
  bool Occupied(int ix, int iy) const { return CentreClearance(ix, iy) <= 0.0f; }
  // True when a point of this cell may lie closer than band_m to an obstacle (outside: true).
  bool BandBlocked(int ix, int iy) const { return !InBounds(ix, iy) || band_[Idx(ix, iy)] != 0; }
  // A lower bound of the distance from p to the nearest obstacle (exact up to float rounding).
  double ClearanceLowerBound(const Vec2& p) const;
  // Direction of increasing clearance at p (zero where the field is flat).
  Vec2 Gradient(const Vec2& p) const;
  CellIndex WorldToCell(const Vec2& p) const;
  Vec2 CellCentre(int ix, int iy) const;

 private:
  std::size_t Idx(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(ix);
  }
  // Lowers distances around occupied cell (ox, oy), limited to the box [lo, hi].
  void Stamp(int ox, int oy, const CellIndex& lo, const CellIndex& hi);
  void ResetBorderDistances(const CellIndex& lo, const CellIndex& hi);
  // Bumps the version and records the box the change touched (lo > hi: nothing).
  void LogChange(const CellIndex& lo, const CellIndex& hi);

  struct Change {
    std::uint64_t version = 0;
    CellIndex lo, hi;
  };

  double need_m_;
  double band_m_;
  double cap_m_ = 0.0;
  float band_threshold_ = 0.0f;
  int width_ = 0;
  int height_ = 0;
  double res_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  int radius_cells_ = 0;
  std::vector<float> stamp_;  // (2r+1)^2 distances from a cell centre to a cell square
  std::vector<float> clear_;
  std::vector<std::uint8_t> band_;
  std::uint64_t version_ = 0;
  std::array<Change, kChangeLog> changes_{};  // changes_[v % kChangeLog] is version v's
};

}  // namespace pe::planner
