#include "agent/planner/operators.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "agent/planner/evaluation.hpp"

namespace pe::planner {

bool OperatorContext::SegmentFree(const Vec2& a, const Vec2& b) const {
  return evaluator ? evaluator->SegmentFree(a, b) : checker->SegmentFree(a, b);
}

FootprintChecker::Hits OperatorContext::SegmentCollisions(const Vec2& a, const Vec2& b) const {
  return evaluator ? evaluator->SegmentCollisions(a, b) : checker->SegmentCollisions(a, b);
}

FootprintChecker::Hits OperatorContext::SegmentCollisionsBelow(const Vec2& a, const Vec2& b,
                                                               long bound) const {
  return evaluator ? evaluator->SegmentCollisionsBelow(a, b, bound)
                   : checker->SegmentCollisionsBelow(a, b, bound);
}

const char* OpName(Op op) {
  switch (op) {
    case Op::kInsert:
      return "insert";
    case Op::kDelete:
      return "delete";
    case Op::kPerturbSmall:
      return "perturb_small";
    case Op::kPerturbLarge:
      return "perturb_large";
    case Op::kSwap:
      return "swap";
    case Op::kSmooth:
      return "smooth";
    case Op::kRepair:
      return "repair";
    case Op::kCrossover:
      return "crossover";
    case Op::kFresh:
      return "fresh";
    case Op::kTighten:
      return "tighten";
    case Op::kFlip:
      return "flip";
  }
  return "?";
}

namespace {

constexpr int kRepairPasses = 3;

int UniformInt(std::mt19937_64& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

double Gauss(std::mt19937_64& rng, double sigma) {
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

// Distance from `from` along `dir` (starting at start_m) to the first point whose clearance
// allows a knot (a free turn disc), or a negative value when there is none within the map.
double MarchToClear(const OperatorContext& ctx, const Vec2& from, const Vec2& dir, double start_m) {
  const double step = ctx.map->resolution_m();
  const double need = ctx.checker->radii().outer_m;
  const double max_m = (ctx.hi - ctx.lo).norm();
  for (double d = start_m; d <= max_m; d += step) {
    const Vec2 q = from + d * dir;
    if (q != ctx.Clamp(q)) return -1.0;
    if (ctx.map->ClearanceLowerBound(q) >= need) return d;
  }
  return -1.0;
}

// Index of the interior knot closest to q, if one lies within tol_m.
int FindKnot(const Path& path, const Vec2& q, double tol_m) {
  int best = -1;
  double best_d = tol_m;
  for (int j = 1; j + 1 < path.size; ++j) {
    const double d = (path.knots[j] - q).norm();
    if (d <= best_d) {
      best = j;
      best_d = d;
    }
  }
  return best;
}

FootprintChecker::Hits Sum(const FootprintChecker::Hits& x, const FootprintChecker::Hits& y) {
  return {x.runs + y.runs, x.cells + y.cells};
}

bool RepairSegment(Path& path, int seg, const OperatorContext& ctx) {
  const Vec2 a = path.knots[seg];
  const Vec2 b = path.knots[seg + 1];
  const auto hit = ctx.checker->FirstBlocked(a, b);
  if (!hit) return false;
  const Vec2 d = b - a;
  if (d.squaredNorm() < 1e-18) return false;
  const Vec2 perp = Vec2(-d.y(), d.x()).normalized();
  const PlannerSettings& s = *ctx.settings;
  RepairMemory& m = path.repair;
  const bool progressive = m.active && (*hit - m.anchor).norm() <= s.repair_memory_radius_m;
  // Where the knot goes: from the anchor along a side, at growing distances, the first spot where
  // the knot can turn and the way to it from the segment's start is free in the current belief.
  Vec2 anchor = *hit;
  // Push directions: sideways, and sideways tilted towards either end of the segment (a detour
  // around an obstacle's end often has to go back or ahead as well as out).
  std::array<Vec2, 6> sides;
  int n_sides = 0;
  double start_m = s.repair_step_m;
  if (progressive) {
    // The obstacle turned out bigger than it looked last time: same way, further out.
    // The remembered direction, and the same side tilted either way (spiralling round).
    anchor = m.anchor;
    constexpr double kC = 0.819, kS = 0.574;  // cos, sin of 35 degrees
    const Vec2 md = m.direction;
    sides[n_sides++] = md;
    sides[n_sides++] = Vec2(kC * md.x() - kS * md.y(), kS * md.x() + kC * md.y());
    sides[n_sides++] = Vec2(kC * md.x() + kS * md.y(), -kS * md.x() + kC * md.y());
    start_m = m.distance_m * s.repair_growth;
  } else {
    const double hint = ctx.map->Gradient(*hit).dot(perp);
    const double side = hint > 0   ? 1.0
                        : hint < 0 ? -1.0
                                   : (UniformInt(*ctx.rng, 0, 1) ? 1.0 : -1.0);
    const Vec2 along = d.normalized();
    constexpr double kTilt = 0.7;  // ~35 degrees
    for (const double sd : {side, -side}) {
      sides[n_sides++] = sd * perp;
      sides[n_sides++] = (sd * perp + kTilt * along).normalized();
      sides[n_sides++] = (sd * perp - kTilt * along).normalized();
    }
  }
  // Candidates along each side at geometrically growing distances; the best is the one whose two
  // new segments cross the fewest obstacles (then the least deep), and a fully free detour ends
  // the search at once.
  const double need = ctx.checker->radii().outer_m;
  constexpr int kTries = 14;  // 0.1 m * 1.5^13 = 19 m: the whole map
  // A progressive repair moves the knot it placed last time (if the path still has it), so the
  // two segments that matter are that knot's; otherwise a new knot splits the blocked segment.
  const int moved = progressive ? FindKnot(path, m.anchor + m.distance_m * m.direction, 1e-6) : -1;
  const Vec2 from = moved >= 0 ? path.knots[moved - 1] : a;
  const Vec2 to = moved >= 0 ? path.knots[moved + 1] : b;
  const FootprintChecker::Hits before = moved >= 0
                                            ? Sum(ctx.SegmentCollisions(from, path.knots[moved]),
                                                  ctx.SegmentCollisions(path.knots[moved], to))
                                            : ctx.SegmentCollisions(a, b);
  long best_score = FootprintChecker::Score(before);
  Vec2 best_q = Vec2::Zero();
  Vec2 best_dir = Vec2::Zero();
  double best_dist = -1.0;
  Vec2 fallback_q = Vec2::Zero();
  Vec2 fallback_dir = Vec2::Zero();
  double fallback_dist = -1.0;
  for (int k = 0; k < n_sides && best_score > 0; ++k) {
    double dist = start_m;
    for (int t = 0; t < kTries; ++t, dist *= 1.5) {
      const Vec2 q = anchor + dist * sides[k];
      if (q != ctx.Clamp(q)) break;
      if (ctx.map->ClearanceLowerBound(q) < need) continue;
      // A candidate that cannot beat the best is given up part way (its walks stop there).
      const FootprintChecker::Hits h1 = ctx.SegmentCollisionsBelow(from, q, best_score);
      const long score1 = FootprintChecker::Score(h1);
      if (score1 >= best_score && !(progressive && h1.runs == 0 && fallback_dist < 0)) {
        continue;  // cannot win
      }
      const FootprintChecker::Hits h2 = ctx.SegmentCollisionsBelow(q, to, best_score - score1);
      const long score = score1 + FootprintChecker::Score(h2);
      if (score < best_score) {
        best_score = score;
        best_q = q;
        best_dir = sides[k];
        best_dist = dist;
        if (score == 0) break;
      } else if (progressive && h1.runs == 0 && fallback_dist < 0) {
        // No full detour yet: the first spot that clears the way from a still moves the knot
        // further out than last time (one step of the spiral).
        fallback_q = q;
        fallback_dir = sides[k];
        fallback_dist = dist;
      }
    }
  }
  if (best_dist < 0 && fallback_dist >= 0) {
    best_q = fallback_q;
    best_dir = fallback_dir;
    best_dist = fallback_dist;
  }
  if (best_dist < 0) return false;
  if (moved >= 0) {
    path.knots[moved] = best_q;
  } else if (!InsertAt(path, seg + 1, best_q, s.max_knots)) {
    // Full path: move the nearer interior end of the segment instead.
    const int e = seg + 1 < path.size - 1 ? seg + 1 : seg;
    if (e <= 0) return false;
    path.knots[e] = best_q;
  }
  m = {true, anchor, best_dir, best_dist, progressive ? m.attempts + 1 : 1};
  return true;
}

bool RepairTurn(Path& path, int knot, const OperatorContext& ctx) {
  if (knot <= 0 || knot >= path.size - 1) return false;  // the robot and the goal stay put
  const Vec2 p = path.knots[knot];
  Vec2 g = ctx.map->Gradient(p);
  if (g.squaredNorm() < 1e-18) {
    const double ang = std::uniform_real_distribution<double>(-kPi, kPi)(*ctx.rng);
    g = Vec2(std::cos(ang), std::sin(ang));
  }
  const Vec2 dir = g.normalized();
  const double march = MarchToClear(ctx, p, dir, 0.0);
  if (march < 0) return false;
  path.knots[knot] = ctx.Clamp(p + (march + ctx.settings->repair_step_m) * dir);
  return true;
}

}  // namespace

bool InsertAt(Path& path, int at, const Vec2& p, int max_knots) {
  if (path.size >= std::min(max_knots, kMaxKnots) || at < 1 || at > path.size - 1) return false;
  for (int j = path.size; j > at; --j) path.knots[j] = path.knots[j - 1];
  path.knots[at] = p;
  ++path.size;
  return true;
}

bool RemoveAt(Path& path, int at) {
  if (at < 1 || at > path.size - 2) return false;
  for (int j = at; j + 1 < path.size; ++j) path.knots[j] = path.knots[j + 1];
  --path.size;
  return true;
}

bool InsertKnot(Path& path, const OperatorContext& ctx) {
  const PlannerSettings& s = *ctx.settings;
  if (path.size >= s.max_knots) return false;
  const int seg = UniformInt(*ctx.rng, 0, path.size - 2);
  const Vec2 a = path.knots[seg];
  const Vec2 b = path.knots[seg + 1];
  const Vec2 d = b - a;
  const double len = d.norm();
  if (len < 2.0 * s.min_knot_spacing_m) return false;
  const double t = std::uniform_real_distribution<double>(0.25, 0.75)(*ctx.rng);
  const Vec2 perp(-d.y() / len, d.x() / len);
  const Vec2 q = ctx.Clamp(a + t * d + Gauss(*ctx.rng, s.insert_offset_m) * perp);
  return InsertAt(path, seg + 1, q, s.max_knots);
}

bool DeleteKnot(Path& path, const OperatorContext& ctx) {
  if (path.size <= 2) return false;
  return RemoveAt(path, UniformInt(*ctx.rng, 1, path.size - 2));
}

bool PerturbKnot(Path& path, double sigma_m, const OperatorContext& ctx) {
  if (path.size <= 2) return false;
  const int j = UniformInt(*ctx.rng, 1, path.size - 2);
  const double dx = Gauss(*ctx.rng, sigma_m);
  const double dy = Gauss(*ctx.rng, sigma_m);
  path.knots[j] = ctx.Clamp(path.knots[j] + Vec2(dx, dy));
  return true;
}

bool SwapKnots(Path& path, const OperatorContext& ctx) {
  if (path.size < 4) return false;
  const int j = UniformInt(*ctx.rng, 1, path.size - 3);
  std::swap(path.knots[j], path.knots[j + 1]);
  return true;
}

bool SmoothCorner(Path& path, const OperatorContext& ctx) {
  if (path.size <= 2) return false;
  const int j = UniformInt(*ctx.rng, 1, path.size - 2);
  const Vec2 mid = 0.5 * (path.knots[j - 1] + path.knots[j + 1]);
  const double u = std::uniform_real_distribution<double>(0.2, 1.0)(*ctx.rng);
  path.knots[j] = ctx.Clamp(path.knots[j] + u * (mid - path.knots[j]));
  return true;
}

namespace {

// Repairs the first blocked segments of a path in up to kRepairPasses passes (checked directly,
// not from the evaluation). The memory of the first repair is kept.
void RepairPasses(Path& path, const OperatorContext& ctx, int passes) {
  const RepairMemory memory = path.repair;
  bool first = true;
  for (int pass = 0; pass < passes; ++pass) {
    int seg = -1;
    for (int i = 0; i + 1 < path.size && seg < 0; ++i) {
      if (!ctx.SegmentFree(path.knots[i], path.knots[i + 1])) seg = i;
    }
    if (seg < 0) break;
    if (!first) path.repair = {};
    if (!RepairSegment(path, seg, ctx)) break;
    if (first) {
      first = false;
      continue;
    }
    path.repair = memory;
  }
  if (!first && memory.active) path.repair = memory;
}

}  // namespace

bool RepairCollision(Path& path, const OperatorContext& ctx) {
  if (!path.collides) return false;
  if (path.first_blocked_segment < 0) return RepairTurn(path, path.first_blocked_turn, ctx);
  if (!RepairSegment(path, path.first_blocked_segment, ctx)) return false;
  // Further passes on the segments that still collide, so one repair can route round several
  // obstacles in a row (the memory stays with the first).
  const RepairMemory memory = path.repair;
  RepairPasses(path, ctx, kRepairPasses - 1);
  path.repair = memory;
  return true;
}

bool FreshPath(Path& path, const OperatorContext& ctx) {
  const Vec2 s = path.start(), g = path.goal();
  const Vec2 d = g - s;
  const int n = std::min(UniformInt(*ctx.rng, 1, 3), ctx.settings->max_knots - 2);
  if (n < 1) return false;
  std::array<std::pair<double, Vec2>, kMaxKnots> knots;
  std::uniform_real_distribution<double> ux(ctx.lo.x(), ctx.hi.x()), uy(ctx.lo.y(), ctx.hi.y());
  for (int i = 0; i < n; ++i) {
    // Insertion sort by progress along start -> goal.
    const Vec2 q(ux(*ctx.rng), uy(*ctx.rng));
    const double t = (q - s).dot(d);
    int j = i;
    for (; j > 0 && knots[j - 1].first > t; --j) knots[j] = knots[j - 1];
    knots[j] = {t, q};
  }
  path.size = 1;
  for (int i = 0; i < n; ++i) path.knots[path.size++] = knots[i].second;
  path.knots[path.size++] = g;
  path.repair = {};
  RepairPasses(path, ctx, kRepairPasses + 1);
  Shortcut(path, ctx);
  return true;
}

bool TightenKnot(Path& path, const OperatorContext& ctx) {
  if (path.collides || path.size <= 2) return false;
  const FootprintChecker& check = *ctx.checker;  // turns; segments through ctx (cached)
  const int j = UniformInt(*ctx.rng, 1, path.size - 2);
  const Vec2 a = path.knots[j - 1], p = path.knots[j], b = path.knots[j + 1];
  if (ctx.SegmentFree(a, b)) {
    RemoveAt(path, j);
    return true;
  }
  // The foot of p on the chord a-b: there the corner at p would vanish.
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  if (l2 < 1e-18) return false;
  const Vec2 foot = a + std::clamp((p - a).dot(d) / l2, 0.0, 1.0) * d;
  const double h_in = j >= 2 ? SegmentHeading(path, j - 2, 0.0) : 0.0;
  double t = 0.5;
  for (int k = 0; k < 4; ++k, t *= 0.5) {
    const Vec2 q = p + t * (foot - p);
    if (!ctx.SegmentFree(a, q) || !ctx.SegmentFree(q, b)) continue;
    const double h1 = std::atan2(q.y() - a.y(), q.x() - a.x());
    const double h2 = std::atan2(b.y() - q.y(), b.x() - q.x());
    if (!check.TurnFree(q, h1, h2)) continue;
    if (j >= 2 && !check.TurnFree(a, h_in, h1)) continue;
    path.knots[j] = q;
    return true;
  }
  return false;
}

bool FlipKnot(Path& path, const OperatorContext& ctx) {
  if (path.size <= 2) return false;
  const int j = UniformInt(*ctx.rng, 1, path.size - 2);
  const Vec2 a = path.knots[j - 1], p = path.knots[j], b = path.knots[j + 1];
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  if (l2 < 1e-18) return false;
  const Vec2 foot = a + std::clamp((p - a).dot(d) / l2, 0.0, 1.0) * d;
  Vec2 dir = foot - p;
  if (dir.squaredNorm() < 1e-12) {
    dir = Vec2(-d.y(), d.x()) * (UniformInt(*ctx.rng, 0, 1) ? 1.0 : -1.0);
  }
  dir.normalize();
  // Into the obstacle, then out of it on the far side.
  const double step = ctx.map->resolution_m();
  const double band = ctx.checker->radii().band_m;
  const double max_m = (ctx.hi - ctx.lo).norm();
  double dist = step;
  bool entered = false;
  for (; dist <= max_m; dist += step) {
    const Vec2 q = p + dist * dir;
    if (q != ctx.Clamp(q)) return false;
    if (ctx.map->ClearanceLowerBound(q) < band) {
      entered = true;
      break;
    }
  }
  if (!entered) return false;
  const double out = MarchToClear(ctx, p, dir, dist);
  if (out < 0) return false;
  path.knots[j] = ctx.Clamp(p + (out + ctx.settings->repair_step_m) * dir);
  path.repair = {};
  RepairPasses(path, ctx, kRepairPasses + 1);
  Shortcut(path, ctx);
  return true;
}

bool Shortcut(Path& path, const OperatorContext& ctx) {
  // Dropping one knot at a time keeps this O(knots) segment checks.
  bool dropped = false;
  for (int i = 0; i + 2 < path.size;) {
    if (ctx.SegmentFree(path.knots[i], path.knots[i + 2])) {
      RemoveAt(path, i + 1);
      dropped = true;
    } else {
      ++i;
    }
  }
  return dropped;
}

bool Crossover(const Path& a, const Path& b, Path& child, const OperatorContext& ctx) {
  const int i = UniformInt(*ctx.rng, 1, a.size - 1);  // a[0, i)
  const int j = UniformInt(*ctx.rng, 1, b.size - 1);  // b[j, end)
  Path out = a;
  out.size = i;
  for (int k = j; k < b.size; ++k) {
    // Parents share ancestors: skip a knot equal to the one before it (a zero-length segment).
    if ((b.knots[k] - out.knots[out.size - 1]).squaredNorm() < 1e-18 && k + 1 < b.size) continue;
    if (out.size >= std::min(ctx.settings->max_knots, kMaxKnots)) return false;
    out.knots[out.size++] = b.knots[k];
  }
  if (out.size < 2) return false;
  child = out;
  return true;
}

}  // namespace pe::planner
