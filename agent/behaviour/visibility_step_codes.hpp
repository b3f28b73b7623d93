#pragma once
// The safe-step codes shared by the visibility field's build (visibility_field.cpp) and its ray
// march (visibility_march.cpp): per padded cell, one byte that says how far a ray may step from
// anywhere in the cell without meeting a blocking cell. Internal to those files; not part of the
// public interface (visibility.hpp).

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pe::behaviour::step_codes {

inline constexpr double kSqrt2 = 1.41421356237309515;
// Step margin: sqrt(2) plus room for the float rounding of the stored distances and for the
// incremental update's 8-neighbour propagation (see VisibilityField::AddBlocked).
inline constexpr double kStepMargin = kSqrt2 + 0.05;
// Safe step codes: 0 = blocking cell; k >= 1: from anywhere in the cell a step of StepCells(k)
// cells meets no blocking cell. Quarter cells up to 32 cells, half cells beyond, up to 95.5.
inline constexpr std::uint8_t kBlockedCode = 0;
inline constexpr double kFineCells = 32.0;
inline constexpr int kFineCodes = 129;  // codes 1..129: (k - 1) / 4
constexpr double StepCellsOf(int code) {
  return code <= kFineCodes ? (code - 1) * 0.25 : kFineCells + (code - kFineCodes) * 0.5;
}
inline std::uint8_t CodeOf(double safe_cells) {
  if (safe_cells < kFineCells) return static_cast<std::uint8_t>(1 + std::floor(safe_cells * 4.0));
  return static_cast<std::uint8_t>(
      std::min(255.0, kFineCodes + std::floor((safe_cells - kFineCells) * 2.0)));
}
// The code of a cell whose centre is dist_cells from the nearest blocking cell centre.
inline std::uint8_t CodeFromDistance(float dist_cells) {
  if (dist_cells == 0.0f) return kBlockedCode;
  return CodeOf(std::max(0.0, static_cast<double>(dist_cells) - kStepMargin));
}
// Distances are kept exact up to this many cells and clamped to it beyond: every use (step codes,
// clearances) needs no more, and the incremental update only has to reach this far.
inline constexpr float kDistCapCells = static_cast<float>(StepCellsOf(255) + kStepMargin + 0.5);

}  // namespace pe::behaviour::step_codes
