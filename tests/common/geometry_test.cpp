#include "common/geometry.hpp"

#include <gtest/gtest.h>

namespace pe {
namespace {

TEST(Geometry, WrapAngleStaysInHalfOpenInterval) {
  EXPECT_NEAR(WrapAngle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(0.5), 0.5, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.5 - 4 * kPi), -0.5, 1e-12);
}

TEST(Geometry, TriangleCentroidIsThePose) {
  const TriangleShape shape{0.45, 0.30};
  const Pose2 pose{1.0, 2.0, 0.7};
  const Triangle t = TriangleVertices(pose, shape);
  const Vec2 centroid = (t[0] + t[1] + t[2]) / 3.0;
  EXPECT_NEAR(centroid.x(), 1.0, 1e-12);
  EXPECT_NEAR(centroid.y(), 2.0, 1e-12);
  EXPECT_NEAR((t[0] - pose.position()).norm(), 0.30, 1e-12);  // apex at 2/3 of the length
  EXPECT_NEAR((t[1] - t[2]).norm(), 0.30, 1e-12);             // base width
  EXPECT_NEAR((ApexPosition(pose, shape) - t[0]).norm(), 0.0, 1e-12);
}

TEST(Geometry, TrianglesIntersectWhenTouchingAndNotWhenApart) {
  const TriangleShape shape{0.45, 0.30};
  const Triangle a = TriangleVertices({0, 0, 0}, shape);
  // Apex of a at x = 0.3; b's rear reaches x = 0.3 when its centroid is at 0.45.
  const Triangle touching = TriangleVertices({0.449, 0, 0}, shape);
  const Triangle apart = TriangleVertices({0.46, 0, 0}, shape);
  EXPECT_TRUE(TrianglesIntersect(a, touching));
  EXPECT_FALSE(TrianglesIntersect(a, apart));
  EXPECT_TRUE(TrianglesIntersect(a, a));
}

TEST(Geometry, RayTriangleDistanceFindsNearestEdge) {
  const Triangle t = TriangleVertices({2.0, 0.0, kPi}, TriangleShape{0.45, 0.30});
  // Facing -x: apex at x = 1.7.
  const auto d = RayTriangleDistance({0, 0}, {1, 0}, t, 10.0);
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(*d, 1.7, 1e-9);
  EXPECT_FALSE(RayTriangleDistance({0, 0}, {-1, 0}, t, 10.0).has_value());
  EXPECT_FALSE(RayTriangleDistance({0, 0}, {1, 0}, t, 1.0).has_value());
  EXPECT_EQ(*RayTriangleDistance({2.0, 0.0}, {1, 0}, t, 10.0), 0.0);
}

TEST(Geometry, SegmentsIntersectIncludingEndpoints) {
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {1, 1}, {0, 1}, {1, 0}));
  EXPECT_TRUE(SegmentsIntersect({0, 0}, {1, 0}, {1, 0}, {2, 5}));
  EXPECT_FALSE(SegmentsIntersect({0, 0}, {1, 0}, {0, 1}, {1, 1}));
}

TEST(Geometry, TriangleBoxOverlap) {
  const Triangle t = {Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  EXPECT_TRUE(TriangleIntersectsBox(t, {0.2, 0.2}, {0.3, 0.3}));
  EXPECT_FALSE(TriangleIntersectsBox(t, {0.6, 0.6}, {0.9, 0.9}));  // beyond the hypotenuse
  EXPECT_TRUE(TriangleIntersectsBox(t, {0.5, 0.5}, {0.9, 0.9}));   // touches it
}

}  // namespace
}  // namespace pe
