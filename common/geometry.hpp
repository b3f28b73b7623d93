#pragma once
// Planar geometry shared by the simulator and the agent: poses, the triangle footprint, and exact
// intersection tests. SI units: metres and radians, world frame (x right, y up).

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>

namespace pe {

using Vec2 = Eigen::Vector2d;

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;  // [rad], counter-clockwise from +x

  Vec2 position() const { return {x, y}; }
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kMetresPerInch = 0.0254;

inline double DegToRad(double deg) { return deg * kPi / 180.0; }
inline double RadToDeg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);

// An isosceles triangle robot; the pose is its centroid (also its turning centre) and its apex
// points along theta.
struct TriangleShape {
  double length_m = 18.0 * kMetresPerInch;  // apex to base, along the heading
  double base_m = 12.0 * kMetresPerInch;    // width of the base (between the wheels)

  // Distance from the centroid to the apex.
  double apex_distance_m() const { return 2.0 * length_m / 3.0; }
  // Radius of the smallest centroid-centred disc that holds the triangle.
  double circumradius_m() const;
};

using Triangle = std::array<Vec2, 3>;

// Vertices in world frame: [0] apex, [1] rear left, [2] rear right (counter-clockwise).
Triangle TriangleVertices(const Pose2& pose, const TriangleShape& shape);

// Point at the triangle's apex.
Vec2 ApexPosition(const Pose2& pose, const TriangleShape& shape);

// True when the two closed triangles share at least one point (separating-axis test).
bool TrianglesIntersect(const Triangle& a, const Triangle& b);

// True when the closed triangle and the closed axis-aligned box [lo, hi] share a point.
bool TriangleIntersectsBox(const Triangle& tri, const Vec2& lo, const Vec2& hi);

// True when the closed segments [a0, a1] and [b0, b1] share a point.
bool SegmentsIntersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);

// Distance along the unit direction `dir` from `origin` to the first point of the triangle's
// boundary, if the ray meets it within max_range. A ray starting inside reports 0.
std::optional<double> RayTriangleDistance(const Vec2& origin, const Vec2& dir, const Triangle& tri,
                                          double max_range);

// True when the point lies inside or on the triangle.
bool PointInTriangle(const Vec2& p, const Triangle& tri);

}  // namespace pe
