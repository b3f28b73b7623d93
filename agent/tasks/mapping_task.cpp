#include "agent/tasks/mapping_task.hpp"

#include <cmath>

namespace pe::agent {

void IntegrateRays(const SensorFrame& frame, OccupancyGrid& grid,
                   std::vector<CellIndex>* newly_occupied) {
  const Vec2 origin = frame.pose.position();
  const double res = grid.resolution_m();
  const double gx = (origin.x() - grid.origin().x()) / res;
  const double gy = (origin.y() - grid.origin().y()) / res;
  // The end cell is the one holding the point just past the reported distance: the simulator
  // reports where the ray enters the obstacle's cell, and float distances are good to ~1e-5 cell.
  const double tol = 1e-3 * res;
  for (const VisionRay& r : frame.rays) {
    const double a = frame.pose.theta + r.angle_rad;
    const double end = r.distance_m + tol;
    const double max_t = (end + 2.0 * res) / res;
    CellIndex prev{0, 0};
    bool have_prev = false;
    bool closed = false;
    // Every cell entered up to `end` but the last becomes free if unknown; the last one (prev)
    // is the end cell.
    for (CellWalk w(gx, gy, std::cos(a), std::sin(a)); w.t <= max_t && w.t * res <= end; w.Step()) {
      if (have_prev && grid.At(prev) == Cell::kUnknown) grid.Set(prev, Cell::kFree);
      if (!grid.InBounds(w.ix, w.iy)) {
        closed = true;  // left the grid: nothing more to mark
        break;
      }
      prev = {w.ix, w.iy};
      have_prev = true;
    }
    if (closed || !have_prev) continue;
    switch (r.hit) {
      case RayHit::kObstacle:
        if (newly_occupied && grid.At(prev) != Cell::kOccupied) newly_occupied->push_back(prev);
        grid.Set(prev, Cell::kOccupied);
        break;
      case RayHit::kNothing:
        if (grid.At(prev) == Cell::kUnknown) grid.Set(prev, Cell::kFree);
        break;
      case RayHit::kRobot:
        break;  // robots are not obstacles, and the cell is not seen through
    }
  }
}

void CloseNarrowGaps(const SensorFrame& frame, double max_gap_m, OccupancyGrid& grid,
                     std::vector<CellIndex>* newly_occupied) {
  const std::size_t n = frame.rays.size();
  if (n < 2 || max_gap_m <= 0.0) return;
  const Vec2 origin = frame.pose.position();
  const double res = grid.resolution_m();
  const auto hit_point = [&](const VisionRay& r) {
    const double a = frame.pose.theta + r.angle_rad;
    return Vec2(origin + r.distance_m * Vec2(std::cos(a), std::sin(a)));
  };
  // Neighbouring rays only (the last and the first are neighbours when the scan closes round).
  const double span =
      std::abs(WrapAngle(frame.rays.back().angle_rad - frame.rays.front().angle_rad));
  const double step = std::abs(WrapAngle(frame.rays[1].angle_rad - frame.rays[0].angle_rad));
  const std::size_t pairs = span <= 1.5 * step ? n : n - 1;
  for (std::size_t i = 0; i < pairs; ++i) {
    const VisionRay& r0 = frame.rays[i];
    const VisionRay& r1 = frame.rays[(i + 1) % n];
    if (r0.hit != RayHit::kObstacle || r1.hit != RayHit::kObstacle) continue;
    const Vec2 a = hit_point(r0);
    const Vec2 b = hit_point(r1);
    const double len = (b - a).norm();
    if (len >= max_gap_m) continue;
    const int steps = static_cast<int>(std::ceil(2.0 * len / res));
    for (int k = 0; k <= steps; ++k) {
      const CellIndex c =
          grid.WorldToCell(a + (b - a) * (steps ? static_cast<double>(k) / steps : 0.0));
      if (!grid.InBounds(c) || grid.At(c) == Cell::kOccupied) continue;
      grid.Set(c, Cell::kOccupied);
      if (newly_occupied) newly_occupied->push_back(c);
    }
  }
}

void IntegrateRanges(const SensorFrame& frame, const TriangleShape& shape,
                     const std::optional<Vec2>& other, OccupancyGrid& grid,
                     std::vector<CellIndex>* newly_occupied) {
  const Vec2 apex = ApexPosition(frame.pose, shape);
  // A robot's hit point lies on its triangle: within its circumradius of its centre, and the
  // sighting (the mean of the vision hits) may be off by a few inches more.
  const double robot_reach_m = shape.circumradius_m() + 4.0 * kMetresPerInch;
  const double tol = 1e-3 * grid.resolution_m();
  for (const RangeReading& r : frame.ranges) {
    if (!(r.distance_m < r.max_m)) continue;  // nothing seen
    const double a = frame.pose.theta + r.angle_rad;
    const Vec2 hit = apex + (r.distance_m + tol) * Vec2(std::cos(a), std::sin(a));
    if (other && (hit - *other).norm() <= robot_reach_m) continue;
    const CellIndex c = grid.WorldToCell(hit);
    if (!grid.InBounds(c) || grid.At(c) == Cell::kOccupied) continue;
    grid.Set(c, Cell::kOccupied);
    if (newly_occupied) newly_occupied->push_back(c);
  }
}

void MappingTask::Run(AgentState& state) {
  IntegrateRays(state.frame, state.belief, &state.occupied_log);
  CloseNarrowGaps(state.frame, shape_.base_m, state.belief, &state.occupied_log);
  std::optional<Vec2> other;
  if (state.sees_other && !state.sightings.empty()) other = state.sightings.back().position;
  IntegrateRanges(state.frame, shape_, other, state.belief, &state.occupied_log);
}

}  // namespace pe::agent
