#include "agent/planner/clearance_map.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace pe::planner {
namespace {

// A box coordinate beyond any map, for "everywhere" and "nothing" boxes.
constexpr int kEverywhere = 1 << 29;

}  // namespace

ClearanceMap::ClearanceMap(double need_m, double band_m) : need_m_(need_m), band_m_(band_m) {
  assert(need_m > 0.0 && band_m >= 0.0 && band_m <= need_m);
}

bool ClearanceMap::Matches(const OccupancyGrid& grid) const {
  return built() && grid.width() == width_ && grid.height() == height_ &&
         grid.resolution_m() == res_ && grid.origin() == origin_;
}

void ClearanceMap::ResetBorderDistances(const CellIndex& lo, const CellIndex& hi) {
  // The map border is a wall: distance from a centre to the outside.
  for (int iy = lo.y; iy <= hi.y; ++iy) {
    for (int ix = lo.x; ix <= hi.x; ++ix) {
      const double d = res_ * std::min({ix + 0.5, iy + 0.5, width_ - ix - 0.5, height_ - iy - 0.5});
      const float v = static_cast<float>(std::min(d, cap_m_));
      clear_[Idx(ix, iy)] = v;
      band_[Idx(ix, iy)] = v < band_threshold_ ? 1 : 0;
    }
  }
}

void ClearanceMap::Rebuild(const OccupancyGrid& grid) {
  width_ = grid.width();
  height_ = grid.height();
  res_ = grid.resolution_m();
  origin_ = grid.origin();
  cap_m_ = need_m_ + 1.5 * res_;
  band_threshold_ = static_cast<float>(band_m_ + 0.5 * std::sqrt(2.0) * res_);
  radius_cells_ = static_cast<int>(std::ceil(cap_m_ / res_)) + 1;
  const int n = 2 * radius_cells_ + 1;
  stamp_.assign(static_cast<std::size_t>(n) * n, 0.0f);
  for (int dy = -radius_cells_; dy <= radius_cells_; ++dy) {
    for (int dx = -radius_cells_; dx <= radius_cells_; ++dx) {
      // Centre of one cell to the nearest point of the other's square.
      const double ex = std::max(std::abs(dx) - 0.5, 0.0);
      const double ey = std::max(std::abs(dy) - 0.5, 0.0);
      stamp_[static_cast<std::size_t>(dy + radius_cells_) * n + (dx + radius_cells_)] =
          static_cast<float>(res_ * std::hypot(ex, ey));
    }
  }
  clear_.assign(static_cast<std::size_t>(width_) * height_, 0.0f);
  band_.assign(clear_.size(), 0);
  ResetBorderDistances({0, 0}, {width_ - 1, height_ - 1});
  for (int iy = 0; iy < height_; ++iy) {
    for (int ix = 0; ix < width_; ++ix) {
      if (grid.At(ix, iy) != Cell::kOccupied) continue;
      // Interior cells cannot be the nearest obstacle of a free cell: stamp the boundary only.
      const bool interior =
          ix > 0 && iy > 0 && ix + 1 < width_ && iy + 1 < height_ &&
          grid.At(ix - 1, iy) == Cell::kOccupied && grid.At(ix + 1, iy) == Cell::kOccupied &&
          grid.At(ix, iy - 1) == Cell::kOccupied && grid.At(ix, iy + 1) == Cell::kOccupied;
      if (interior) {
        clear_[Idx(ix, iy)] = 0.0f;
        band_[Idx(ix, iy)] = 1;
      } else {
        Stamp(ix, iy, {0, 0}, {width_ - 1, height_ - 1});
      }
    }
  }
  // Everything may have changed, the map's size included.
  LogChange({-kEverywhere, -kEverywhere}, {kEverywhere, kEverywhere});
}

void ClearanceMap::Stamp(int ox, int oy, const CellIndex& lo, const CellIndex& hi) {
  const int r = radius_cells_;
  const int n = 2 * r + 1;
  const int x0 = std::max(ox - r, lo.x), x1 = std::min(ox + r, hi.x);
  const int y0 = std::max(oy - r, lo.y), y1 = std::min(oy + r, hi.y);
  const float band = band_threshold_;
  for (int iy = y0; iy <= y1; ++iy) {
    const float* row = &stamp_[static_cast<std::size_t>(iy - oy + r) * n + (x0 - ox + r)];
    float* c = &clear_[Idx(x0, iy)];
    std::uint8_t* b = &band_[Idx(x0, iy)];
    for (int ix = x0; ix <= x1; ++ix, ++row, ++c, ++b) {
      if (*row < *c) {
        *c = *row;
        if (*c < band) *b = 1;
      }
    }
  }
}

void ClearanceMap::MarkOccupied(std::span<const CellIndex> cells) {
  assert(built());
  CellIndex lo{kEverywhere, kEverywhere}, hi{-kEverywhere, -kEverywhere};  // empty
  for (const CellIndex& cell : cells) {
    if (!InBounds(cell.x, cell.y)) continue;
    Stamp(cell.x, cell.y, {0, 0}, {width_ - 1, height_ - 1});
    lo = {std::min(lo.x, cell.x - radius_cells_), std::min(lo.y, cell.y - radius_cells_)};
    hi = {std::max(hi.x, cell.x + radius_cells_), std::max(hi.y, cell.y + radius_cells_)};
  }
  LogChange(lo, hi);
}

void ClearanceMap::MarkFreed(const OccupancyGrid& grid, std::span<const CellIndex> cells) {
  assert(Matches(grid));
  if (cells.empty()) return;
  CellIndex lo{width_, height_}, hi{-1, -1};
  for (const CellIndex& c : cells) {
    lo = {std::min(lo.x, c.x), std::min(lo.y, c.y)};
    hi = {std::max(hi.x, c.x), std::max(hi.y, c.y)};
  }
  // Cells within the cap of a freed cell may have lost their nearest obstacle: reset them and
  // re-stamp from every occupied cell that can reach them.
  const int r = radius_cells_;
  const CellIndex rlo{std::max(lo.x - r, 0), std::max(lo.y - r, 0)};
  const CellIndex rhi{std::min(hi.x + r, width_ - 1), std::min(hi.y + r, height_ - 1)};
  ResetBorderDistances(rlo, rhi);
  for (int iy = std::max(rlo.y - r, 0); iy <= std::min(rhi.y + r, height_ - 1); ++iy) {
    for (int ix = std::max(rlo.x - r, 0); ix <= std::min(rhi.x + r, width_ - 1); ++ix) {
      if (grid.At(ix, iy) == Cell::kOccupied) Stamp(ix, iy, rlo, rhi);
    }
  }
  LogChange(rlo, rhi);
}

void ClearanceMap::LogChange(const CellIndex& lo, const CellIndex& hi) {
  ++version_;
  changes_[version_ % kChangeLog] = {version_, lo, hi};
}

bool ClearanceMap::UnchangedSince(std::uint64_t version, const CellIndex& lo,
                                  const CellIndex& hi) const {
  if (version == version_) return true;
  if (version == 0 || version > version_ || version_ - version >= kChangeLog) return false;
  for (std::uint64_t v = version + 1; v <= version_; ++v) {
    const Change& c = changes_[v % kChangeLog];
    assert(c.version == v);
    if (c.lo.x <= hi.x && lo.x <= c.hi.x && c.lo.y <= hi.y && lo.y <= c.hi.y) return false;
  }
  return true;
}

CellIndex ClearanceMap::WorldToCell(const Vec2& p) const {
  return {static_cast<int>(std::floor((p.x() - origin_.x()) / res_)),
          static_cast<int>(std::floor((p.y() - origin_.y()) / res_))};
}

Vec2 ClearanceMap::CellCentre(int ix, int iy) const {
  return {origin_.x() + (ix + 0.5) * res_, origin_.y() + (iy + 0.5) * res_};
}

double ClearanceMap::ClearanceLowerBound(const Vec2& p) const {
  const CellIndex c = WorldToCell(p);
  if (!InBounds(c.x, c.y)) return 0.0;
  // Triangle inequality from the cell centre.
  return std::max(0.0, clear_[Idx(c.x, c.y)] - (p - CellCentre(c.x, c.y)).norm());
}

Vec2 ClearanceMap::Gradient(const Vec2& p) const {
  const CellIndex c = WorldToCell(p);
  const double gx = CentreClearance(c.x + 1, c.y) - CentreClearance(c.x - 1, c.y);
  const double gy = CentreClearance(c.x, c.y + 1) - CentreClearance(c.x, c.y - 1);
  return {gx, gy};
}

}  // namespace pe::planner
