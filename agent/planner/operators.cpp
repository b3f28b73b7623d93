#include "agent/planner/operators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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
    case Op::kTighten:
      return "tighten";
    case Op::kFlip:
      return "flip";
    case Op::kWalk:
      return "walk";
  }
  return "?";
}

namespace {

constexpr int kRepairPasses = 3;
// Threading a passage looks this many turning radii either side of it for room to turn.
constexpr double kThreadReach = 8.0;

int UniformInt(std::mt19937_64& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

double Gauss(std::mt19937_64& rng, double sigma) {
  return std::normal_distribution<double>(0.0, sigma)(rng);
}

// Distance from `from` along `dir` (starting at start_m, in steps of a cell) to the first point
// whose clearance allows a knot (a free turn disc), or a negative value when there is none within
// the map (or within max_m).
double MarchToClear(const OperatorContext& ctx, const Vec2& from, const Vec2& dir, double start_m,
                    double max_m = std::numeric_limits<double>::infinity()) {
  const double step = ctx.map->resolution_m();
  const double need = ctx.checker->radii().outer_m;
  const double end_m = std::min(max_m, (ctx.hi - ctx.lo).norm());
  for (long i = 0;;) {
    const double d = start_m + static_cast<double>(i) * step;
    if (d > end_m) return -1.0;
    const Vec2 q = from + d * dir;
    if (q != ctx.Clamp(q)) return -1.0;
    const double c = ctx.map->ClearanceLowerBound(q);
    if (c >= need) return d;
    // Clearance grows by at most a step per step (plus the bound's slack of up to 1.5 cells
    // across two cells), so the steps in between cannot qualify.
    i += std::max(1L, static_cast<long>((need - c) / step - 1.5));
  }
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

// Two knots that take the robot straight through a passage narrower than its turning disc beside
// `hit` (a blocked cell of a->b): scanning sideways from the hit, the first free stretch between
// band-blocked cells, if it is too narrow for a knot; the line through its middle, near a->b's
// direction, to the first spots either side where the robot can turn. Returns the score of
// a -> p1 -> p2 -> b for the best line, or `bound` when no line scores below it.
long ThreadPassage(const OperatorContext& ctx, const Vec2& a, const Vec2& b, const Vec2& hit,
                   long bound, Vec2& p1, Vec2& p2, bool score_to_b = true) {
  const ClearanceMap& map = *ctx.map;
  const double res = map.resolution_m();
  const double need = ctx.checker->radii().outer_m;
  const double scan_m = 0.5 * kThreadReach * need;  // a wider passage has room for a plain knot
  const Vec2 along = (b - a).normalized();
  const Vec2 perp(-along.y(), along.x());
  const auto blocked = [&](const Vec2& p) {
    const CellIndex c = map.WorldToCell(p);
    return map.BandBlocked(c.x, c.y);
  };
  long best = bound;
  for (const double side : {1.0, -1.0}) {
    const Vec2 sd = side * perp;
    double u = 0.0;
    while (u <= scan_m && blocked(hit + u * sd)) u += res;
    const double u0 = u;
    while (u <= u0 + scan_m && !blocked(hit + u * sd)) u += res;
    if (u0 > scan_m || u > u0 + scan_m) continue;  // no free stretch, or open ground
    const Vec2 c = hit + 0.5 * (u0 + u) * sd;
    if (map.ClearanceLowerBound(c) >= need) continue;
    // Lines through the middle: along the passage (square to the walls either side, from the
    // clearance slopes at the stretch's ends), along a->b, and a->b tilted either way.
    const Vec2 across = map.Gradient(hit + u0 * sd) - map.Gradient(hit + (u - res) * sd);
    std::array<Vec2, 4> lines;
    int n_lines = 0;
    if (across.squaredNorm() > 1e-18) {
      Vec2 through(-across.y(), across.x());
      lines[n_lines++] = through.dot(along) < 0 ? -through.normalized() : through.normalized();
    }
    constexpr double kTilt = 0.5;  // radians
    lines[n_lines++] = along;
    for (const double tilt : {kTilt, -kTilt}) {
      lines[n_lines++] = Vec2(std::cos(tilt) * along.x() - std::sin(tilt) * along.y(),
                              std::sin(tilt) * along.x() + std::cos(tilt) * along.y());
    }
    for (int li = 0; li < n_lines; ++li) {
      const Vec2& dir = lines[li];
      const double ahead = MarchToClear(ctx, c, dir, 0.0, 2.0 * scan_m);
      if (ahead < 0) continue;
      const double back = MarchToClear(ctx, c, -dir, 0.0, 2.0 * scan_m);
      if (back < 0) continue;
      const Vec2 q1 = ctx.Clamp(c - (back + ctx.settings->repair_step_m) * dir);
      const Vec2 q2 = ctx.Clamp(c + (ahead + ctx.settings->repair_step_m) * dir);
      long sc = FootprintChecker::Score(ctx.SegmentCollisionsBelow(q1, q2, best));
      if (sc >= best) continue;
      sc += FootprintChecker::Score(ctx.SegmentCollisionsBelow(a, q1, best - sc));
      if (sc >= best) continue;
      if (score_to_b) sc += FootprintChecker::Score(ctx.SegmentCollisionsBelow(q2, b, best - sc));
      if (sc >= best) continue;
      best = sc;
      p1 = q1;
      p2 = q2;
    }
  }
  return best;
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
  // No detour is free: perhaps a passage too narrow to turn in is, threaded by two knots.
  if (!progressive && best_score > 0 && path.size + 2 <= std::min(s.max_knots, kMaxKnots)) {
    Vec2 p1 = Vec2::Zero(), p2 = Vec2::Zero();
    if (ThreadPassage(ctx, a, b, *hit, best_score, p1, p2) < best_score) {
      InsertAt(path, seg + 1, p1, s.max_knots);
      InsertAt(path, seg + 2, p2, s.max_knots);
      m = {};
      return true;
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

bool WalkPath(Path& path, const OperatorContext& ctx) {
  const Vec2 s = path.start(), g = path.goal();
  const double res = ctx.map->resolution_m();
  const double need = ctx.checker->radii().outer_m;
  const double max_m = (ctx.hi - ctx.lo).norm();
  constexpr int kRays = 8;            // per step
  constexpr int kRayBudget = 400;     // per walk: its cost is bounded whatever the map
  constexpr int kThreadsPerStep = 2;  // rays whose obstacle is searched for a narrow passage
  constexpr int kTrail = 64;          // knots before the shortcut
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::array<Vec2, kTrail> trail;
  std::array<Vec2, kTrail> dead;  // knots backed out of: dead ends
  int n = 1, n_dead = 0;
  trail[0] = s;
  // How greedy this walk is: the share of its steps that take the spot nearest the goal (the
  // others take a random one of the rays' spots), so that walks go every way round.
  const double greed = 0.5 + 0.5 * unit(*ctx.rng);
  const auto visited = [&](const Vec2& q) {
    for (int i = 0; i < n; ++i) {
      if ((trail[i] - q).squaredNorm() < need * need) return true;
    }
    for (int i = 0; i < n_dead; ++i) {
      if ((dead[i] - q).squaredNorm() < need * need) return true;
    }
    return false;
  };
  int rays = 0;
  while (!ctx.SegmentFree(trail[n - 1], g)) {
    if (rays >= kRayBudget || n + 3 > kTrail) return false;
    // The next knot: of a few rays (most of them aimed roughly at the goal), a spot on new ground
    // that the robot can reach straight from here and turn at; the one nearest the goal when
    // greedy, else any.
    const Vec2 cur = trail[n - 1];
    const Vec2 to_goal = g - cur;
    const double aim = std::atan2(to_goal.y(), to_goal.x());
    double best_d = std::numeric_limits<double>::infinity();
    Vec2 best_q = cur, best_via = cur;
    bool via = false;
    const bool greedy = unit(*ctx.rng) < greed;
    int threads_left = kThreadsPerStep;
    for (int k = 0; k < kRays; ++k, ++rays) {
      const bool anywhere = unit(*ctx.rng) < 0.25;
      const double ang = anywhere ? kPi * (2.0 * unit(*ctx.rng) - 1.0) : aim + Gauss(*ctx.rng, 1.0);
      const Vec2 dir(std::cos(ang), std::sin(ang));
      const double run = ctx.checker->FreeRun(cur, dir, max_m) - res;
      if (threads_left > 0 && run < max_m - 2.0 * res) {
        --threads_left;
        // The ray meets an obstacle: a narrow passage beside the hit is threaded.
        Vec2 p1 = Vec2::Zero(), p2 = Vec2::Zero();
        const Vec2 hit = cur + (run + 1.5 * res) * dir;
        if (ThreadPassage(ctx, cur, hit + res * dir, hit, 1, p1, p2, false) < 1 && !visited(p2)) {
          const double d = greedy ? (g - p2).norm() : unit(*ctx.rng);
          if (d < best_d) {
            best_d = d;
            best_q = p2;
            best_via = p1;
            via = true;
          }
        }
      }
      if (run < 2.0 * res) continue;
      // A random spot along the ray, backed off towards the robot to where it can turn.
      const double t = run * std::uniform_real_distribution<double>(0.3, 1.0)(*ctx.rng);
      const Vec2 far = cur + t * dir;
      const double back = MarchToClear(ctx, far, -dir, 0.0, t - ctx.settings->min_knot_spacing_m);
      if (back < 0) continue;
      const Vec2 q = far - back * dir;
      if (visited(q)) continue;
      const double d = greedy ? (g - q).norm() : unit(*ctx.rng);
      if (d < best_d) {
        best_d = d;
        best_q = q;
        via = false;
      }
    }
    if (!std::isfinite(best_d)) {
      // A dead end: back out of it (depth first) and remember it.
      if (n == 1) return false;
      if (n_dead < kTrail) dead[n_dead++] = trail[n - 1];
      --n;
      continue;
    }
    if (via) trail[n++] = best_via;
    trail[n++] = best_q;
  }
  trail[n++] = g;
  // Shortcut: drop every knot whose neighbours see each other.
  for (int i = 0; i + 2 < n;) {
    if (ctx.SegmentFree(trail[i], trail[i + 2])) {
      std::copy(trail.begin() + i + 2, trail.begin() + n, trail.begin() + i + 1);
      --n;
    } else {
      ++i;
    }
  }
  if (n > std::min(ctx.settings->max_knots, kMaxKnots)) return false;
  std::copy(trail.begin(), trail.begin() + n, path.knots.begin());
  path.size = n;
  path.repair = {};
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
