#include "common/geometry.hpp"

#include <algorithm>
#include <limits>

namespace pe {

double WrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

double TriangleShape::circumradius_m() const {
  const double rear = std::hypot(length_m / 3.0, base_m / 2.0);
  return std::max(apex_distance_m(), rear);
}

Triangle TriangleVertices(const Pose2& pose, const TriangleShape& shape) {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const auto to_world = [&](double bx, double by) {
    return Vec2(pose.x + c * bx - s * by, pose.y + s * bx + c * by);
  };
  const double front = shape.apex_distance_m();
  const double back = -shape.length_m / 3.0;
  const double half = shape.base_m / 2.0;
  return {to_world(front, 0.0), to_world(back, half), to_world(back, -half)};
}

Vec2 ApexPosition(const Pose2& pose, const TriangleShape& shape) {
  const double d = shape.apex_distance_m();
  return {pose.x + d * std::cos(pose.theta), pose.y + d * std::sin(pose.theta)};
}

namespace {

// Projects points onto an axis and returns [min, max].
template <typename Points>
std::pair<double, double> Project(const Points& pts, const Vec2& axis) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Vec2& p : pts) {
    const double v = p.dot(axis);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

template <typename A, typename B>
bool SeparatedOnEdgeNormals(const A& poly, const A& poly_for_axes, const B& other) {
  const std::size_t n = poly_for_axes.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = poly_for_axes[(i + 1) % n] - poly_for_axes[i];
    const Vec2 axis(-e.y(), e.x());
    const auto [a0, a1] = Project(poly, axis);
    const auto [b0, b1] = Project(other, axis);
    if (a1 < b0 || b1 < a0) return true;
  }
  return false;
}

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

bool TrianglesIntersect(const Triangle& a, const Triangle& b) {
  return !SeparatedOnEdgeNormals(a, a, b) && !SeparatedOnEdgeNormals(a, b, b);
}

bool TriangleIntersectsBox(const Triangle& tri, const Vec2& lo, const Vec2& hi) {
  // Box axes first (cheap bounding-box rejection), then the triangle's edge normals.
  for (int k = 0; k < 2; ++k) {
    const double tmin = std::min({tri[0][k], tri[1][k], tri[2][k]});
    const double tmax = std::max({tri[0][k], tri[1][k], tri[2][k]});
    if (tmax < lo[k] || hi[k] < tmin) return false;
  }
  const std::array<Vec2, 4> box = {lo, Vec2(hi.x(), lo.y()), hi, Vec2(lo.x(), hi.y())};
  for (int i = 0; i < 3; ++i) {
    const Vec2 e = tri[(i + 1) % 3] - tri[i];
    const Vec2 axis(-e.y(), e.x());
    const auto [a0, a1] = Project(tri, axis);
    const auto [b0, b1] = Project(box, axis);
    if (a1 < b0 || b1 < a0) return false;
  }
  return true;
}

bool SegmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 r = a1 - a0;
  const Vec2 s = b1 - b0;
  const double d1 = Cross(r, b0 - a0);
  const double d2 = Cross(r, b1 - a0);
  const double d3 = Cross(s, a0 - b0);
  const double d4 = Cross(s, a1 - b0);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  const auto on_segment = [](const Vec2& p, const Vec2& q, const Vec2& x) {
    return std::min(p.x(), q.x()) <= x.x() && x.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= x.y() && x.y() <= std::max(p.y(), q.y());
  };
  return (d1 == 0 && on_segment(a0, a1, b0)) || (d2 == 0 && on_segment(a0, a1, b1)) ||
         (d3 == 0 && on_segment(b0, b1, a0)) || (d4 == 0 && on_segment(b0, b1, a1));
}

bool PointInTriangle(const Vec2& p, const Triangle& tri) {
  const double c0 = Cross(tri[1] - tri[0], p - tri[0]);
  const double c1 = Cross(tri[2] - tri[1], p - tri[1]);
  const double c2 = Cross(tri[0] - tri[2], p - tri[2]);
  const bool has_neg = c0 < 0 || c1 < 0 || c2 < 0;
  const bool has_pos = c0 > 0 || c1 > 0 || c2 > 0;
  return !(has_neg && has_pos);
}

std::optional<double> RayTriangleDistance(const Vec2& origin, const Vec2& dir, const Triangle& tri,
                                          double max_range) {
  if (PointInTriangle(origin, tri)) return 0.0;
  std::optional<double> best;
  for (int i = 0; i < 3; ++i) {
    const Vec2 p = tri[i];
    const Vec2 e = tri[(i + 1) % 3] - p;
    const double denom = Cross(dir, e);
    if (std::abs(denom) < 1e-15) continue;  // parallel: the other edges report the hit
    const Vec2 w = p - origin;
    const double t = Cross(w, e) / denom;    // along the ray
    const double u = Cross(w, dir) / denom;  // along the edge
    if (t >= 0.0 && t <= max_range && u >= 0.0 && u <= 1.0 && (!best || t < *best)) best = t;
  }
  return best;
}

}  // namespace pe
