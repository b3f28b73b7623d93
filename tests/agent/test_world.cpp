#include "test_world.hpp"

#include <cmath>

namespace pe::agent::fake {
namespace {

struct Hit {
  double distance_m;
  RayHit kind;
};

Hit Cast(const TestWorld& w, const Vec2& origin, double angle, double range_m) {
  const Vec2 dir(std::cos(angle), std::sin(angle));
  Hit h{range_m, RayHit::kNothing};
  const double d_grid = CastRay(w.grid, origin, dir, range_m);
  if (d_grid < range_m) h = {d_grid, RayHit::kObstacle};
  if (w.other) {
    const auto d =
        RayTriangleDistance(origin, dir, TriangleVertices(*w.other, w.other_shape), range_m);
    if (d && *d < h.distance_m) h = {*d, RayHit::kRobot};
  }
  return h;
}

}  // namespace

AgentConfig TestConfig(Role role, const std::string& id) {
  AgentConfig c;
  c.robot_id = id;
  c.role = role;
  if (role == Role::kEvader) c.goal = GoalConfig{60 * kMetresPerInch, 540 * kMetresPerInch, 0.3048};
  return c;
}

TestWorld EmptyWorld(const AgentConfig& c) {
  TestWorld w;
  const int width = static_cast<int>(std::lround(c.world.width_m / c.world.resolution_m));
  const int height = static_cast<int>(std::lround(c.world.height_m / c.world.resolution_m));
  w.grid = OccupancyGrid(width, height, c.world.resolution_m,
                         Vec2(c.world.origin_x_m, c.world.origin_y_m), Cell::kFree);
  w.other_shape = c.footprint;
  return w;
}

void FillBox(OccupancyGrid& grid, const Vec2& lo, const Vec2& hi) {
  const CellIndex a = grid.WorldToCell(lo);
  const CellIndex b = grid.WorldToCell(hi);
  for (int y = a.y; y <= b.y; ++y) {
    for (int x = a.x; x <= b.x; ++x) {
      if (grid.InBounds(x, y)) grid.Set(x, y, Cell::kOccupied);
    }
  }
}

SensorFrame MakeFrame(const AgentConfig& c, const TestWorld& w, const Pose2& pose,
                      std::int64_t tick, std::int64_t nonce) {
  SensorFrame f;
  f.nonce = nonce;
  f.tick = tick;
  f.utime_us = std::llround(static_cast<double>(tick) * 1e6 / c.timing.tick_hz);
  f.robot_id = c.robot_id;
  f.pose = pose;
  const Vec2 apex = ApexPosition(pose, c.footprint);
  for (int i = 0; i < 3; ++i) {
    const double a = DegToRad(c.range_sensors[i].angle_deg);
    const double max_m = c.range_sensors[i].max_m;
    f.ranges[i] = {a, Cast(w, apex, pose.theta + a, max_m).distance_m, max_m};
  }
  const int n = c.vision.rays;
  const double fov = DegToRad(c.vision.fov_deg);
  f.vision_range_m = c.vision.range_m;
  for (int i = 0; i < n; ++i) {
    const double rel = c.vision.fov_deg >= 360.0 ? -kPi + fov * i / n
                                                 : -fov / 2.0 + (n > 1 ? fov * i / (n - 1) : 0.0);
    const Hit h = Cast(w, pose.position(), pose.theta + rel, c.vision.range_m);
    VisionRay r;
    r.angle_rad = static_cast<float>(rel);
    r.distance_m = static_cast<float>(h.distance_m);
    r.hit = h.kind;
    if (h.kind == RayHit::kRobot) {
      if (f.robot_ids.empty()) f.robot_ids.push_back(w.other_id);
      r.robot_class = w.other_class;
      r.robot_index = 0;
    }
    f.rays.push_back(r);
  }
  return f;
}

}  // namespace pe::agent::fake
