#include "agent/planner/evaluation.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <limits>

namespace pe::planner {

double EarlyTurnTerm::Value(const Path& path) const {
  double sum = 0.0;
  const int n = std::min(knots_, path.size - 1);
  for (int i = 0; i < n; ++i) sum += path.knot_arc_m[i];
  return sum;
}

Evaluation::Evaluation(double collision_weight, double arc_weight, double penetration_weight,
                       int flee_knots)
    : collision_weight_(collision_weight),
      arc_weight_(arc_weight),
      penetration_weight_(penetration_weight) {
  default_flee_term_ = std::make_shared<EarlyTurnTerm>(flee_knots);
  flee_term_ = AddTerm(default_flee_term_, 0.0);
}

void Evaluation::set_flee_term(std::shared_ptr<const Term> term) {
  terms_[flee_term_].term = term ? std::move(term) : default_flee_term_;
  ++version_;
}

void Evaluation::set_collision_weight(double w) {
  collision_weight_ = w;
  ++version_;
}

void Evaluation::set_arc_weight(double w) {
  arc_weight_ = w;
  ++version_;
}

void Evaluation::set_penetration_weight(double w) {
  penetration_weight_ = w;
  ++version_;
}

void Evaluation::set_flee_weight(double flee_weight) { SetTermWeight(flee_term_, -flee_weight); }

Evaluation::TermId Evaluation::AddTerm(std::shared_ptr<const Term> term, double weight) {
  assert(term);
  terms_.push_back({std::move(term), weight});
  ++version_;
  return static_cast<TermId>(terms_.size() - 1);
}

void Evaluation::SetTermWeight(TermId id, double weight) {
  assert(id >= 0 && id < static_cast<TermId>(terms_.size()) && terms_[id].term);
  terms_[id].weight = weight;
  ++version_;
}

void Evaluation::RemoveTerm(TermId id) {
  assert(id >= 0 && id < static_cast<TermId>(terms_.size()) && id != flee_term_);
  terms_[id] = {};
  ++version_;
}

double Evaluation::Cost(const Path& path) const {
  // The paper zeroes the length of a colliding path so that infeasible paths compete on their
  // collisions, not on their length.
  double f = (path.collides ? path.penetration_m * penetration_weight_ : path.length_m) +
             path.collisions * collision_weight_ + path.arc_m * arc_weight_;
  for (const Weighted& w : terms_) {
    if (w.term && w.weight != 0.0) f += w.weight * w.term->Value(path);
  }
  return f;
}

Evaluator::Evaluator(const TriangleShape& robot, const FootprintChecker& checker,
                     const ClearanceMap& map)
    : apex_m_(robot.apex_distance_m()),
      start_(robot, checker, map),
      checker_(&checker),
      map_(&map),
      segments_(std::size_t{1} << kCacheBits),
      turns_(std::size_t{1} << kCacheBits),
      start_turns_(std::size_t{1} << kStartCacheBits),
      start_segments_(std::size_t{1} << kStartCacheBits) {}

namespace {

std::uint64_t Mix(std::uint64_t h, double v) {
  h ^= std::bit_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdULL;
}

}  // namespace

FootprintChecker::Hits Evaluator::SegmentCollisions(const Vec2& a, const Vec2& b) {
  return SegmentCollisionsBelow(a, b, std::numeric_limits<long>::max());
}

FootprintChecker::Hits Evaluator::SegmentCollisionsBelow(const Vec2& a, const Vec2& b, long bound) {
  const std::uint64_t h = Mix(Mix(Mix(Mix(1, a.x()), a.y()), b.x()), b.y());
  SegmentEntry& e = segments_[h >> (64 - kCacheBits)];
  const std::uint64_t v = map_->version();
  if (e.version != 0 && e.ax == a.x() && e.ay == a.y() && e.bx == b.x() && e.by == b.y()) {
    // The traversal reads only cells between the endpoints' cells: an entry whose box no map
    // change has touched since still holds (the mapping task adds cells near the robot every
    // tick, and most of the population's segments lie elsewhere).
    const CellIndex ca = map_->WorldToCell(a), cb = map_->WorldToCell(b);
    if (e.version == v ||
        map_->UnchangedSince(e.version, {std::min(ca.x, cb.x), std::min(ca.y, cb.y)},
                             {std::max(ca.x, cb.x), std::max(ca.y, cb.y)})) {
      e.version = v;
      ++counters_.segment_hits;
      return e.hits;
    }
  }
  ++counters_.segment_checks;
  const FootprintChecker::Hits hits = checker_->SegmentCollisionsBelow(a, b, bound);
  if (FootprintChecker::Score(hits) < bound) e = {a.x(), a.y(), b.x(), b.y(), v, hits};
  return hits;
}

bool Evaluator::TurnFree(const Vec2& p, double h_in, double h_out) {
  // Most knots are far from obstacles: one lookup settles them without the cache.
  const double c = map_->ClearanceLowerBound(p);
  if (c >= checker_->radii().outer_m) return true;
  if (c < checker_->radii().inner_m) return false;
  const std::uint64_t h = Mix(Mix(Mix(Mix(2, p.x()), p.y()), h_in), h_out);
  TurnEntry& e = turns_[h >> (64 - kCacheBits)];
  const std::uint64_t v = map_->version();
  if (e.version != 0 && e.px == p.x() && e.py == p.y() && e.h_in == h_in && e.h_out == h_out) {
    // The turn check reads the cells within the apex radius of p.
    const double reach = checker_->radii().outer_m + map_->resolution_m();
    if (e.version == v || map_->UnchangedSince(e.version, map_->WorldToCell(p - Vec2(reach, reach)),
                                               map_->WorldToCell(p + Vec2(reach, reach)))) {
      e.version = v;
      ++counters_.turn_hits;
      return e.free;
    }
  }
  ++counters_.turn_checks;
  e = {p.x(), p.y(), h_in, h_out, v, checker_->TurnFree(p, h_in, h_out)};
  return e.free;
}

bool Evaluator::StartTurnFree(const Vec2& p, double h_in, double h_out) {
  const std::uint64_t h = Mix(Mix(Mix(Mix(3, p.x()), p.y()), h_in), h_out);
  StartEntry& e = start_turns_[h >> (64 - kStartCacheBits)];
  const std::uint64_t v = map_->version();
  if (e.version == v && e.k0 == p.x() && e.k1 == p.y() && e.k2 == h_in && e.k3 == h_out) {
    return e.free;
  }
  e = {p.x(), p.y(), h_in, h_out, 0.0, v, start_.TurnFree(p, h_in, h_out), {}};
  return e.free;
}

FootprintChecker::Hits Evaluator::StartSegmentHits(const Vec2& a, const Vec2& b, double heading,
                                                   const FootprintChecker::Hits& hits) {
  if (hits.runs == 0) return hits;
  // The hits in are SegmentCollisions(a, b) on this map version: a function of the key too.
  const std::uint64_t h = Mix(Mix(Mix(Mix(Mix(4, a.x()), a.y()), b.x()), b.y()), heading);
  StartEntry& e = start_segments_[h >> (64 - kStartCacheBits)];
  const std::uint64_t v = map_->version();
  if (e.version == v && e.k0 == a.x() && e.k1 == a.y() && e.k2 == b.x() && e.k3 == b.y() &&
      e.k4 == heading) {
    return e.hits;
  }
  e = {a.x(), a.y(), b.x(), b.y(), heading, v, false, start_.SegmentHits(a, b, heading, hits)};
  return e.hits;
}

double Evaluator::TurnDeficit(const Vec2& p) const {
  // How much closer than the apex radius the knot is to an obstacle: a slope out of the corner.
  return std::max(0.0, checker_->radii().outer_m - map_->ClearanceLowerBound(p));
}

void Evaluator::Evaluate(Path& path, double start_heading_rad, const Evaluation& evaluation) {
  assert(path.size >= 2);
  double h_prev = start_heading_rad;
  double length = 0.0, arc = 0.0;
  int collisions = 0;
  int blocked_cells = 0;
  double turn_deficit = 0.0;
  path.first_blocked_segment = -1;
  path.first_blocked_turn = -1;
  path.reverse_first = false;
  for (int i = 0; i + 1 < path.size; ++i) {
    const Vec2& a = path.knots[i];
    const Vec2& b = path.knots[i + 1];
    const double h = SegmentHeading(path, i, h_prev);
    // Knot 0 is where the robot stands: a conservative failure there is settled exactly.
    const bool at_robot = i == 0;
    const auto turn_free = [&](double to) {
      return TurnFree(a, h_prev, to) || (at_robot && StartTurnFree(a, h_prev, to));
    };
    bool turn_ok = turn_free(h);
    // The body's heading along the segment: the segment's own, or (the first segment, when the
    // robot cannot turn onto it) the opposite one, driving back.
    double body = h;
    if (at_robot && !turn_ok && max_reverse_m_ > 0.0 && (b - a).norm() <= max_reverse_m_ &&
        turn_free(WrapAngle(h + kPi))) {
      body = WrapAngle(h + kPi);
      turn_ok = true;
      path.reverse_first = true;
    }
    const double knot_arc = apex_m_ * std::abs(WrapAngle(body - h_prev));
    path.knot_arc_m[i] = knot_arc;
    arc += knot_arc;
    length += (b - a).norm();
    if (!turn_ok) {
      ++collisions;
      turn_deficit += TurnDeficit(a);
      if (path.first_blocked_turn < 0) path.first_blocked_turn = i;
    }
    FootprintChecker::Hits hits = SegmentCollisions(a, b);
    if (at_robot) hits = StartSegmentHits(a, b, body, hits);
    if (hits.runs > 0) {
      collisions += hits.runs;
      blocked_cells += hits.cells;
      if (path.first_blocked_segment < 0) path.first_blocked_segment = i;
    }
    h_prev = body;
  }
  // Arriving at the goal: the triangle stands there facing along the last segment.
  path.knot_arc_m[path.size - 1] = 0.0;
  if (!TurnFree(path.goal(), h_prev, h_prev)) {
    ++collisions;
    turn_deficit += TurnDeficit(path.goal());
    if (path.first_blocked_turn < 0) path.first_blocked_turn = path.size - 1;
  }
  path.length_m = length;
  path.arc_m = arc;
  path.collisions = collisions;
  path.penetration_m = blocked_cells * map_->resolution_m() + turn_deficit;
  path.collides = collisions > 0;
  path.cost = evaluation.Cost(path);
}

}  // namespace pe::planner
