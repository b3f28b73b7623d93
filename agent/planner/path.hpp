#pragma once
// A candidate path: knots in the continuous plane from the robot's position (knot 0) to the goal
// (last knot), in a fixed-size array so that copying and mutating paths never allocates.

#include <array>
#include <cstdint>

#include "common/geometry.hpp"

namespace pe::planner {

inline constexpr int kMaxKnots = 32;

// What a failed repair left behind (progressive modification, paper end of section II): where the
// path hit the obstacle, which way its knot was pushed and how far. The next repair of a collision
// near `anchor` pushes the same way, further.
struct RepairMemory {
  bool active = false;
  Vec2 anchor = Vec2::Zero();     // collision point of the first repair
  Vec2 direction = Vec2::Zero();  // unit push direction
  double distance_m = 0.0;        // how far from the anchor the knot was put
  int attempts = 0;
};

struct Path {
  std::array<Vec2, kMaxKnots> knots{};
  int size = 0;  // >= 2 once initialised

  // Evaluation results (filled by Evaluator::Evaluate).
  bool collides = false;
  int collisions =
      0;  // C: obstacle crossings of the segments (runs of blocked cells) + blocked turns
  double length_m = 0.0;       // sum of segment lengths (before the paper's zeroing)
  double arc_m = 0.0;          // sum of apex arc lengths
  double penetration_m = 0.0;  // segment inside blocked cells + blocked turns' clearance deficit
  double cost = 0.0;           // F
  std::array<double, kMaxKnots> knot_arc_m{};  // apex arc at each knot (0 at the goal)
  // Index of the first blocked segment (i -> i+1), or -1; first blocked turn knot, or -1.
  int first_blocked_segment = -1;
  int first_blocked_turn = -1;
  // The robot drives the first segment backwards (it cannot turn onto it where it stands).
  bool reverse_first = false;

  RepairMemory repair;

  const Vec2& start() const { return knots[0]; }
  const Vec2& goal() const { return knots[size - 1]; }
  int interior() const { return size - 2; }
};

// (collides?, F): every feasible path ranks above every colliding one (docs/DESIGN.md section 10).
inline bool Better(const Path& a, const Path& b) {
  if (a.collides != b.collides) return !a.collides;
  return a.cost < b.cost;
}

// Heading of segment i -> i+1, or `fallback` for a zero-length segment.
inline double SegmentHeading(const Path& p, int i, double fallback) {
  const Vec2 d = p.knots[i + 1] - p.knots[i];
  return d.squaredNorm() > 1e-18 ? std::atan2(d.y(), d.x()) : fallback;
}

}  // namespace pe::planner
