#include "agent/tasks/mapping_task.hpp"

#include <cassert>
#include <cmath>

namespace pe::agent {

void UnknownBlocks::Reset(const OccupancyGrid& grid) {
  width_ = grid.width();
  height_ = grid.height();
  blocks_x_ = (width_ + kCells - 1) >> kShift;
  blocks_y_ = (height_ + kCells - 1) >> kShift;
  unknown_.assign(static_cast<std::size_t>(blocks_x_) * blocks_y_, 0);
  for (int by = 0; by < blocks_y_; ++by) {
    for (int bx = 0; bx < blocks_x_; ++bx) {
      int count = 0;
      for (int iy = by * kCells; iy < (by + 1) * kCells; ++iy) {
        for (int ix = bx * kCells; ix < (bx + 1) * kCells; ++ix) {
          count += !grid.InBounds(ix, iy) || grid.At(ix, iy) == Cell::kUnknown;
        }
      }
      unknown_[static_cast<std::size_t>(by) * blocks_x_ + bx] = static_cast<std::uint8_t>(count);
    }
  }
}

namespace {

// Sets cell c (on the map) to v, keeping `unknown` current.
void Mark(OccupancyGrid& grid, const CellIndex& c, Cell v, UnknownBlocks* unknown) {
  if (unknown && grid.At(c) == Cell::kUnknown) unknown->MarkKnown(c.x, c.y);
  grid.Set(c, v);
}

}  // namespace

void IntegrateRays(const SensorFrame& frame, OccupancyGrid& grid,
                   std::vector<CellIndex>* newly_occupied, UnknownBlocks* unknown) {
  assert(!unknown || unknown->Matches(grid));
  const Vec2 origin = frame.pose.position();
  const double res = grid.resolution_m();
  const double gx = (origin.x() - grid.origin().x()) / res;
  const double gy = (origin.y() - grid.origin().y()) / res;
  // The end cell is the one holding the point just past the reported distance: the simulator
  // reports where the ray enters the obstacle's cell, and float distances are good to ~1e-5 cell.
  const double tol = 1e-3 * res;
  constexpr int kShift = UnknownBlocks::kShift;
  constexpr int kLast = UnknownBlocks::kCells - 1;
  for (const VisionRay& r : frame.rays) {
    const double a = frame.pose.theta + r.angle_rad;
    const Vec2 dir(std::cos(a), std::sin(a));
    const double end = r.distance_m + tol;
    const double max_t = (end + 2.0 * res) / res;
    CellIndex prev{0, 0};
    bool have_prev = false;
    bool closed = false;
    // Cell by cell (CellWalk): every cell entered up to `end` but the last becomes free if unknown,
    // the last one (prev) is the end cell.
    for (CellWalk w(gx, gy, dir.x(), dir.y()); w.t <= max_t;) {
      if (w.t * res > end) break;
      const int bx = w.ix >> kShift, by = w.iy >> kShift;
      if (unknown && unknown->AllKnown(bx, by)) {
        // Nothing in this block to mark: leap it when the ray goes on past it. The cell before
        // it (prev) is freed at the next cell, as it would have been at the block's first.
        CellWalk ahead = w;
        ahead.LeaveBox(bx << kShift, (bx << kShift) + kLast, by << kShift, (by << kShift) + kLast);
        if (ahead.t * res <= end) {
          w = ahead;
          continue;
        }
      }
      if (have_prev && grid.At(prev) == Cell::kUnknown) Mark(grid, prev, Cell::kFree, unknown);
      if (!grid.InBounds(w.ix, w.iy)) {
        closed = true;  // left the grid: nothing more to mark
        break;
      }
      prev = {w.ix, w.iy};
      have_prev = true;
      w.Step();
    }
    if (closed || !have_prev) continue;
    switch (r.hit) {
      case RayHit::kObstacle:
        if (newly_occupied && grid.At(prev) != Cell::kOccupied) newly_occupied->push_back(prev);
        Mark(grid, prev, Cell::kOccupied, unknown);
        break;
      case RayHit::kNothing:
        if (grid.At(prev) == Cell::kUnknown) Mark(grid, prev, Cell::kFree, unknown);
        break;
      case RayHit::kRobot:
        break;  // robots are not obstacles, and the cell is not seen through
    }
  }
}

void IntegrateRanges(const SensorFrame& frame, const TriangleShape& shape,
                     const std::optional<Vec2>& other, OccupancyGrid& grid,
                     std::vector<CellIndex>* newly_occupied, UnknownBlocks* unknown) {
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
    Mark(grid, c, Cell::kOccupied, unknown);
    if (newly_occupied) newly_occupied->push_back(c);
  }
}

void MappingTask::Run(AgentState& state) {
  if (!unknown_.Matches(state.belief)) unknown_.Reset(state.belief);
  IntegrateRays(state.frame, state.belief, &state.occupied_log, &unknown_);
  std::optional<Vec2> other;
  if (state.sees_other && !state.sightings.empty()) other = state.sightings.back().position;
  IntegrateRanges(state.frame, shape_, other, state.belief, &state.occupied_log, &unknown_);
}

}  // namespace pe::agent
