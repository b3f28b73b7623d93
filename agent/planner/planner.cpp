#include "agent/planner/planner.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace pe::planner {
namespace {

double DistToSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// The operators chosen by credit: all but the walk, which runs at a fixed rate.
constexpr int kCredited = static_cast<int>(Op::kWalk);
static_assert(kCredited == kOpCount - 1, "the walk is the last operator");

const PlannerSettings& Validated(const PlannerSettings& s) {
  ValidatePlannerSettings(s);
  return s;
}

}  // namespace

Signature PathSignature(const Path& path) {
  std::array<double, kMaxKnots> cum{};
  for (int i = 1; i < path.size; ++i)
    cum[i] = cum[i - 1] + (path.knots[i] - path.knots[i - 1]).norm();
  const double total = cum[path.size - 1];
  Signature sig;
  int seg = 0;
  for (int k = 0; k < kNicheSamples; ++k) {
    const double at = total * (k + 1) / (kNicheSamples + 1);
    while (seg + 2 < path.size && cum[seg + 1] < at) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double t = len > 0 ? std::clamp((at - cum[seg]) / len, 0.0, 1.0) : 0.0;
    sig[k] = path.knots[seg] + t * (path.knots[seg + 1] - path.knots[seg]);
  }
  return sig;
}

double SignatureDistance(const Signature& a, const Signature& b) {
  double d2 = 0.0;
  for (int k = 0; k < kNicheSamples; ++k) d2 = std::max(d2, (a[k] - b[k]).squaredNorm());
  return std::sqrt(d2);
}

Planner::Planner(const PlannerSettings& settings, const TriangleShape& robot, std::uint64_t seed)
    : settings_(Validated(settings)),
      robot_(robot),
      rng_(seed),
      clearance_(FootprintRadii::For(robot, settings.clearance_margin_m).outer_m,
                 FootprintRadii::For(robot, settings.clearance_margin_m).band_m),
      checker_(FootprintRadii::For(robot, settings.clearance_margin_m), clearance_),
      evaluator_(robot, checker_, clearance_),
      evaluation_(settings.collision_weight, settings.arc_weight, settings.penetration_weight,
                  settings.flee_knots),
      start_footprint_(robot, checker_, clearance_),
      route_(checker_, start_footprint_, clearance_, 0.5 * robot.base_m),
      ctx_{&settings_, &checker_, &clearance_, Vec2::Zero(), Vec2::Zero(), &rng_, &evaluator_} {
  credit_.fill(0.5);
  evaluator_.set_max_reverse_m(settings_.max_reverse_m);
}

void Planner::SetStart(const Pose2& pose) {
  start_ = pose;
  has_start_ = true;
  const Vec2 p = pose.position();
  for (Path& path : population_) {
    path.knots[0] = p;
    while (path.size > 2) {
      const Vec2& k1 = path.knots[1];
      const Vec2& k2 = path.knots[2];
      const double d1 = (p - k1).norm();
      const bool reached = d1 < settings_.knot_reached_m;
      const bool passed = (p - k1).dot(k2 - k1) > 0.0 && DistToSegment(p, k1, k2) < d1;
      if (!reached && !passed) break;
      RemoveAt(path, 1);
    }
  }
  dirty_ = true;
}

void Planner::SetGoal(const Vec2& goal) {
  goal_ = goal;
  has_goal_ = true;
  for (Path& path : population_) path.knots[path.size - 1] = goal;
  dirty_ = true;
}

void Planner::NotifyOccupied(std::span<const CellIndex> cells) {
  if (clearance_.built() && !rebuild_) clearance_.MarkOccupied(cells);
}

void Planner::NotifyFreed(const OccupancyGrid& belief, std::span<const CellIndex> cells) {
  if (clearance_.Matches(belief) && !rebuild_) clearance_.MarkFreed(belief, cells);
}

void Planner::Prepare(const OccupancyGrid& belief) {
  assert(has_start_ && has_goal_);
  if (rebuild_ || !clearance_.Matches(belief)) {
    clearance_.Rebuild(belief);
    rebuild_ = false;
    const double band = checker_.radii().band_m;
    ctx_.lo = belief.origin() + Vec2(band, band);
    ctx_.hi = belief.origin() + Vec2(belief.width_m() - band, belief.height_m() - band);
  }
  if (population_.empty()) Initialise();
  if (dirty_ || seen_map_version_ != clearance_.version() ||
      seen_eval_version_ != evaluation_.version()) {
    Reevaluate();
  }
}

Path Planner::RandomPath() {
  Path path;
  path.knots[0] = start_.position();
  path.size = 1;
  const Vec2 s = start_.position();
  const Vec2 d = goal_ - s;
  const double len = d.norm();
  const Vec2 perp = len > 0 ? Vec2(-d.y() / len, d.x() / len) : Vec2(0, 1);
  const int n = std::uniform_int_distribution<int>(settings_.initial_knots_max > 0 ? 1 : 0,
                                                   settings_.initial_knots_max)(rng_);
  std::array<double, kMaxKnots> ts{};
  for (int i = 0; i < n; ++i) {
    // Insertion sort keeps the knots in order along the line.
    const double t = std::uniform_real_distribution<double>(0.05, 0.95)(rng_);
    int j = i;
    for (; j > 0 && ts[j - 1] > t; --j) ts[j] = ts[j - 1];
    ts[j] = t;
  }
  // Knots scattered about the straight line (a wide band: the planner must find its own way).
  std::normal_distribution<double> side(0.0, 0.3 * len + 0.1);
  for (int i = 0; i < n; ++i) {
    path.knots[path.size++] = ctx_.Clamp(s + ts[i] * d + side(rng_) * perp);
  }
  path.knots[path.size++] = goal_;
  return path;
}

void Planner::Initialise() {
  population_.clear();
  population_.reserve(settings_.population);
  Path straight;
  straight.knots[0] = start_.position();
  straight.knots[1] = goal_;
  straight.size = 2;
  population_.push_back(straight);
  while (static_cast<int>(population_.size()) < settings_.population) {
    population_.push_back(RandomPath());
  }
  signatures_.resize(population_.size());
  distances_.assign(population_.size() * population_.size(), 0.0);
  best_ = 0;
  dirty_ = true;
}

void Planner::Reevaluate() {
  for (Path& path : population_) evaluator_.Evaluate(path, start_.theta, evaluation_);
  const int n = static_cast<int>(population_.size());
  for (int i = 0; i < n; ++i) signatures_[i] = PathSignature(population_[i]);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < n; ++k) {
      distances_[i * n + k] = SignatureDistance(signatures_[i], signatures_[k]);
    }
  }
  seen_map_version_ = clearance_.version();
  seen_eval_version_ = evaluation_.version();
  dirty_ = false;
  int top = 0;
  for (int i = 1; i < static_cast<int>(population_.size()); ++i) {
    if (Better(population_[i], population_[top])) top = i;
  }
  ConsiderBest(top);
}

void Planner::ConsiderBest(int candidate) {
  if (candidate == best_) return;
  const Path& cand = population_[candidate];
  const Path& best = population_[best_];
  if (!Better(cand, best)) return;
  const double h_best = SegmentHeading(best, 0, start_.theta);
  const double h_cand = SegmentHeading(cand, 0, start_.theta);
  const double turn = std::abs(WrapAngle(h_cand - h_best));
  // Hysteresis: a feasible path that would swing the robot round must be clearly better.
  const bool jerky = turn > settings_.switch_heading_rad;
  if (jerky && !best.collides && cand.cost > best.cost - settings_.switch_margin_m) {
    ++stats_.switches_held_back;
    return;
  }
  best_ = candidate;
  ++stats_.best_switches;
  if (jerky) ++stats_.jerky_switches;
  stats_.last_switch_heading_change_rad = turn;
}

Op Planner::PickOp() {
  // The walk builds a whole path from scratch and costs as much as tens of other cycles, so it runs
  // at a fixed rate rather than by credit (where its many small wins would make it crowd out the
  // cheap operators).
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(rng_) < settings_.walk_probability) return Op::kWalk;
  // EP/N-style adaptive choice: probability follows each operator's recent success rate, with a
  // floor so that no operator dies out.
  const std::array<double, kOpCount> p = CreditProbabilities();
  double u = unit(rng_);
  for (int i = 0; i < kCredited - 1; ++i) {
    if (u < p[i]) return static_cast<Op>(i);
    u -= p[i];
  }
  return static_cast<Op>(kCredited - 1);
}

std::array<double, kOpCount> Planner::CreditProbabilities() const {
  // The operators chosen by credit share 1 between them; the walk's entry stays 0.
  double sum = 0.0;
  for (int i = 0; i < kCredited; ++i) sum += credit_[i];
  const double floor = settings_.min_op_probability;
  const double scale = 1.0 - kCredited * floor;
  std::array<double, kOpCount> p{};
  for (int i = 0; i < kCredited; ++i) {
    p[i] = floor + scale * (sum > 0 ? credit_[i] / sum : 1.0 / kCredited);
  }
  return p;
}

int Planner::Tournament() {
  const int n = static_cast<int>(population_.size());
  std::uniform_int_distribution<int> pick(0, n - 1);
  const int a = pick(rng_);
  const int b = pick(rng_);
  return Better(population_[b], population_[a]) ? b : a;
}

int Planner::Worst() const {
  int worst = best_ == 0 ? 1 : 0;
  for (int i = 0; i < static_cast<int>(population_.size()); ++i) {
    if (i != best_ && Better(population_[worst], population_[i])) worst = i;
  }
  return worst;
}

void Planner::Store(int slot, const Path& path, const Signature& sig) {
  const int n = static_cast<int>(population_.size());
  population_[slot] = path;
  signatures_[slot] = sig;
  for (int k = 0; k < n; ++k) {
    const double d = k == slot ? 0.0 : SignatureDistance(sig, signatures_[k]);
    distances_[slot * n + k] = d;
    distances_[k * n + slot] = d;
  }
}

int Planner::ReplacementFor(const Path& child, const Signature& sig) {
  const double r = settings_.niche_radius_m;
  const int n = static_cast<int>(population_.size());
  if (r > 0.0) {
    // Its own niche: the child competes with the worst of the paths like it (never the best).
    int near = -1;
    for (int i = 0; i < n; ++i) {
      if (i == best_ || SignatureDistance(sig, signatures_[i]) > r) continue;
      if (near < 0 || Better(population_[near], population_[i])) near = i;
    }
    if (near >= 0) {
      if (!Better(child, population_[near])) return -1;
      ++stats_.niche_replacements;
      return near;
    }
    // A new way round (or the best's own niche): it takes the slot of the worst redundant path,
    // one that a better path of its own niche stands for.
    if (!child.collides) {
      int redundant = -1;
      for (int i = 0; i < n; ++i) {
        if (i == best_ || (redundant >= 0 && Better(population_[i], population_[redundant]))) {
          continue;
        }
        for (int k = 0; k < n; ++k) {
          if (k != i && distances_[i * n + k] <= r && Better(population_[k], population_[i])) {
            redundant = i;
            break;
          }
        }
      }
      if (redundant >= 0) {
        ++stats_.novel_replacements;
        return redundant;
      }
    }
  }
  const int worst = Worst();
  return Better(population_[worst], child) ? -1 : worst;
}

void Planner::Cycle() {
  ++stats_.cycles;
  const int parent = Tournament();
  // A colliding parent is repaired half of the time whatever the credits say (EP/N repairs
  // infeasible paths first).
  const bool force_repair =
      population_[parent].collides && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < 0.5;
  const Op op = force_repair ? Op::kRepair : PickOp();
  child_ = population_[parent];
  bool applied = false;
  switch (op) {
    case Op::kInsert:
      applied = InsertKnot(child_, ctx_);
      break;
    case Op::kDelete:
      applied = DeleteKnot(child_, ctx_);
      break;
    case Op::kPerturbSmall:
      applied = PerturbKnot(child_, settings_.small_step_m, ctx_);
      break;
    case Op::kPerturbLarge:
      applied = PerturbKnot(child_, settings_.large_step_m, ctx_);
      break;
    case Op::kSwap:
      applied = SwapKnots(child_, ctx_);
      break;
    case Op::kSmooth:
      applied = SmoothCorner(child_, ctx_);
      break;
    case Op::kRepair:
      applied = RepairCollision(child_, ctx_);
      break;
    case Op::kTighten:
      applied = TightenKnot(child_, ctx_);
      break;
    case Op::kFlip:
      applied = FlipKnot(child_, ctx_);
      break;
    case Op::kWalk:
      applied = WalkPath(child_, ctx_);
      break;
    case Op::kCrossover: {
      const int other = Tournament();
      applied = Crossover(population_[parent], population_[other], child_, ctx_);
      break;
    }
  }
  const int k = static_cast<int>(op);
  ++stats_.op_uses[k];
  bool improved = false;
  if (applied) {
    evaluator_.Evaluate(child_, start_.theta, evaluation_);
    improved = Better(child_, population_[parent]);
  }
  const double decay = settings_.credit_decay;
  credit_[k] = decay * credit_[k] + (1.0 - decay) * (improved ? 1.0 : 0.0);
  if (!applied) return;
  if (improved) ++stats_.op_improvements[k];
  if (op == Op::kRepair && child_.repair.attempts > 1 &&
      child_.repair.attempts > population_[parent].repair.attempts) {
    ++stats_.progressive_repairs;
    stats_.progressive_improvements += improved;
  }
  // A copy of a path already held would only crowd out diversity.
  for (const Path& p : population_) {
    if (p.cost == child_.cost && p.size == child_.size && p.collides == child_.collides) {
      ++stats_.duplicates_rejected;
      return;
    }
  }
  const Signature sig = PathSignature(child_);
  const int slot = ReplacementFor(child_, sig);
  if (slot < 0) return;
  Store(slot, child_, sig);
  ++stats_.children_accepted;
  ConsiderBest(slot);
}

void Planner::MaybeSeedRoute() {
  if (settings_.route_interval_cycles <= 0) return;
  if (!Best().collides) {
    no_route_ = false;
    return;
  }
  const bool new_goal = !route_tried_ || route_goal_ != goal_;
  if (!new_goal &&
      stats_.cycles - route_cycle_ < static_cast<std::uint64_t>(settings_.route_interval_cycles)) {
    return;
  }
  route_tried_ = true;
  route_goal_ = goal_;
  route_cycle_ = stats_.cycles;
  ++stats_.route_searches;
  // Near the robot the bare footprint decides (it stands there already): a circumradius and the
  // margin around it.
  const double free_radius = robot_.circumradius_m() + settings_.clearance_margin_m;
  const std::optional<std::vector<Vec2>> knots =
      route_.Find(start_, goal_, settings_.max_knots, free_radius);
  no_route_ = !knots.has_value();
  if (!knots || knots->size() < 2) return;
  Path route;
  for (const Vec2& k : *knots) route.knots[route.size++] = k;
  evaluator_.Evaluate(route, start_.theta, evaluation_);
  const int slot = Worst();
  if (!Better(route, population_[slot])) return;
  Store(slot, route, PathSignature(route));
  ++stats_.routes_seeded;
  ConsiderBest(slot);
}

void Planner::EscapeStartTurn() {
  if (settings_.start_escape_m <= 0.0) return;
  const Path& best = population_[best_];
  if (!best.collides || best.first_blocked_turn != 0) return;
  // The robot cannot turn onto the best path where it stands (a pocket, or a wall close beside
  // it). The operators never move knot 0, so only a knot that happened to land on the line of the
  // robot's heading (a spot it can reach without turning, and turn at) got it out; until then it
  // spun on the spot. Each spot ahead, and behind as a reversed first segment, from which the
  // robot can turn onto the rest of the path is tried; the best of them joins if it beats the path.
  ++stats_.start_escapes_tried;
  const Vec2 p0 = start_.position();
  const Vec2 ahead(std::cos(start_.theta), std::sin(start_.theta));
  Path trial;
  Path found;
  bool have = false;
  const double step = settings_.start_escape_step_m;
  const double reverse_m = std::min(settings_.start_escape_m, settings_.max_reverse_m);
  const int spots = static_cast<int>(std::floor(settings_.start_escape_m / step + 1e-9));
  for (int k = 1; k <= spots; ++k) {
    const double d = k * step;
    for (const double s : {d, -d}) {
      if (s < 0.0 && -s > reverse_m + 1e-9) continue;
      const Vec2 p = p0 + s * ahead;
      if (p != ctx_.Clamp(p)) continue;
      trial = best;
      if (!InsertAt(trial, 1, p, settings_.max_knots)) return;
      evaluator_.Evaluate(trial, start_.theta, evaluation_);
      if (trial.first_blocked_turn == 0 || (trial.first_blocked_segment == 0)) continue;
      if (!have || Better(trial, found)) found = trial;
      have = true;
    }
  }
  if (!have || !Better(found, best)) return;
  const int slot = Worst();
  Store(slot, found, PathSignature(found));
  ++stats_.start_escapes;
  ConsiderBest(slot);
}

void Planner::RunCycles(const OccupancyGrid& belief, int cycles) {
  if (!has_start_ || !has_goal_) return;
  Prepare(belief);
  MaybeSeedRoute();
  EscapeStartTurn();
  for (int i = 0; i < cycles; ++i) Cycle();
}

void Planner::RunUntil(const OccupancyGrid& belief, const std::function<bool()>& out_of_time) {
  if (!has_start_ || !has_goal_) return;
  Prepare(belief);
  MaybeSeedRoute();
  EscapeStartTurn();
  while (!out_of_time()) {
    for (int i = 0; i < 8; ++i) Cycle();
  }
}

PlannerStats Planner::stats() const {
  PlannerStats s = stats_;
  const std::array<double, kOpCount> p = CreditProbabilities();
  const double walk = settings_.walk_probability;
  for (int i = 0; i < kOpCount; ++i) s.op_probability[i] = (1.0 - walk) * p[i];
  s.op_probability[static_cast<int>(Op::kWalk)] = walk;
  s.map_version = clearance_.version();
  s.route_cells_expanded = route_.cells_expanded();
  s.evaluator = evaluator_.counters();
  return s;
}

}  // namespace pe::planner
