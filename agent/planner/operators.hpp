#pragma once
// The planner's mutation operators (paper section II, after EP/N). Each takes a path (a copy of a
// parent), changes it, and returns false when it does not apply (then the path is unchanged).
// All keep knot 0 (the robot) and the last knot (the goal) in place, keep 2 <= size <= max_knots,
// and keep interior knots inside the bounds of the context.

#include <array>
#include <random>

#include "agent/planner/clearance_map.hpp"
#include "agent/planner/footprint.hpp"
#include "agent/planner/path.hpp"
#include "agent/planner/settings.hpp"

namespace pe::planner {

class Evaluator;

enum class Op : int {
  kInsert = 0,
  kDelete,
  kPerturbSmall,
  kPerturbLarge,
  kSwap,
  kSmooth,
  kRepair,
  kCrossover,
  kTighten,
  kFlip,
  kWalk,
};
inline constexpr int kOpCount = 11;
const char* OpName(Op op);

struct OperatorContext {
  const PlannerSettings* settings;
  const FootprintChecker* checker;
  const ClearanceMap* map;
  Vec2 lo;  // interior knots stay in [lo, hi]
  Vec2 hi;
  std::mt19937_64* rng;
  // Optional: segment checks go through its cache (the planner sets it; tests may leave it out).
  Evaluator* evaluator = nullptr;

  bool SegmentFree(const Vec2& a, const Vec2& b) const;
  FootprintChecker::Hits SegmentCollisions(const Vec2& a, const Vec2& b) const;
  FootprintChecker::Hits SegmentCollisionsBelow(const Vec2& a, const Vec2& b, long bound) const;

  Vec2 Clamp(const Vec2& p) const { return p.cwiseMax(lo).cwiseMin(hi); }
};

// Primitive edits (no randomness): insert `p` before index `at` (1 <= at <= size-1); remove the
// interior knot `at`. Return false when the size limit forbids it.
bool InsertAt(Path& path, int at, const Vec2& p, int max_knots);
bool RemoveAt(Path& path, int at);

// A new knot near the middle of a random segment, offset sideways.
bool InsertKnot(Path& path, const OperatorContext& ctx);
// Removes a random interior knot.
bool DeleteKnot(Path& path, const OperatorContext& ctx);
// Moves a random interior knot by a Gaussian step of sigma_m in x and y.
bool PerturbKnot(Path& path, double sigma_m, const OperatorContext& ctx);
// Swaps two adjacent interior knots.
bool SwapKnots(Path& path, const OperatorContext& ctx);
// Moves a random interior knot part of the way towards the midpoint of its neighbours.
bool SmoothCorner(Path& path, const OperatorContext& ctx);
// Repairs the first collision of an evaluated path: the knot at a blocked segment's first blocked
// cell (new, or the one a previous repair placed) is pushed sideways off the obstacle until its
// turn is clear in the current belief; a blocked interior turn pushes its knot uphill in
// clearance. Candidates: from the collision point, sideways (both sides, and tilted 35 degrees
// towards either end of the segment) at geometrically growing distances; the one whose two new
// segments cross the fewest obstacles (then the least deep) wins. Progressive modification: a
// collision within repair_memory_radius_m of the remembered anchor moves the remembered knot from
// the same anchor, on the same side (the remembered direction or it tilted +-35 degrees), at least
// repair_growth times further than before, so that the path spirals off an obstacle that is
// revealed bit by bit.
bool RepairCollision(Path& path, const OperatorContext& ctx);
// Diversity that arrives feasible (a new way round, not a change of an old one): a random walk from
// the robot to the goal, each step straight to a spot the robot can reach and turn at. Of 8 rays
// per step (most aimed roughly at the goal), it takes the spot nearest the goal (on a share of the
// steps that each walk draws, else a random one), never within a turning radius of where it has
// been; a ray that meets an obstacle beside a passage too narrow to turn in may thread it instead.
// Dead ends are backed out of, depth first. Then the path is shortcut. Returns false (the path
// unchanged) when 400 rays do not reach the goal or the shortcut path has too many knots.
bool WalkPath(Path& path, const OperatorContext& ctx);
// Taut string (the optimum is the taut path round the obstacles): moves a random interior knot of a
// feasible path straight towards the line between its neighbours, as far as its two segments and
// its turn stay free (half the way, else 1/4, 1/8, 1/16 of it), and drops the knot when the
// shortcut between its neighbours is free. Returns false when no move keeps the path free.
bool TightenKnot(Path& path, const OperatorContext& ctx);
// Another way round (a jump of homotopy class that small steps cannot make): a random interior
// knot is carried straight across the obstacle its corner bends round (towards and past the chord
// of its neighbours, through the blocked cells) to the first spot beyond it where it can turn,
// then the path is repaired and shortcut. Returns false when there is no obstacle to cross.
bool FlipKnot(Path& path, const OperatorContext& ctx);
// Shortcut: walking along the path, drops every knot whose neighbours see each other (segments
// only; turns are left to the evaluation). Returns true when a knot was dropped.
bool Shortcut(Path& path, const OperatorContext& ctx);
// One-point crossover: child = a's knots before a random cut + b's knots from a random cut on.
bool Crossover(const Path& a, const Path& b, Path& child, const OperatorContext& ctx);

}  // namespace pe::planner
