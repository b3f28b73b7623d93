#pragma once
// The evaluation F of a path, as a list of weighted terms (paper section II and VI):
//   F = (collides ? P * P_w : sum seg lengths) + C * C_w + (sum arc lengths) * A_w
//       + sum_i w_i * T_i(path)
// The length, C and arc terms are the paper's. P (penetration, metres of segment inside blocked
// cells) is ours: it replaces the zeroed length of a colliding path so that colliding paths have a
// slope towards getting out (with C alone, long runs of children tie); P_w is a setting. behaviours
// add their own terms T_i (for example the evader's flee reward, EarlyTurnTerm with a negative
// weight) instead of editing the planner. Paths are ranked by (collides?, F): see Better() in
// path.hpp.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agent/planner/clearance_map.hpp"
#include "agent/planner/footprint.hpp"
#include "agent/planner/path.hpp"
#include "agent/planner/start_footprint.hpp"

namespace pe::planner {

// A behaviour's extra criterion. Value() sees an evaluated path (knots, per-knot arcs, length,
// collisions) and must be cheap: it runs for every child.
class Term {
 public:
  virtual ~Term() = default;
  virtual double Value(const Path& path) const = 0;
  virtual std::string name() const = 0;
};

// Sum of the apex arc lengths at the first `knots` knots (knot 0 = the turn from the robot's
// heading). With a NEGATIVE weight it rewards an immediate sharp turn: the evader's flee mode
// (docs/DESIGN.md section 10 reads the paper's "favor paths that allow the evader to turn" this
// way).
class EarlyTurnTerm : public Term {
 public:
  explicit EarlyTurnTerm(int knots) : knots_(knots) {}
  double Value(const Path& path) const override;
  std::string name() const override { return "early_turn"; }

 private:
  int knots_;
};

class Evaluation {
 public:
  using TermId = int;

  Evaluation(double collision_weight, double arc_weight, double penetration_weight, int flee_knots);

  double collision_weight() const { return collision_weight_; }  // C_w
  double arc_weight() const { return arc_weight_; }              // A_w
  void set_collision_weight(double w);
  void set_arc_weight(double w);
  double penetration_weight() const { return penetration_weight_; }  // P_w
  void set_penetration_weight(double w);

  // Flee: F gets -flee_weight * (arc lengths at the first flee_knots knots). 0 switches it off.
  void set_flee_weight(double flee_weight);
  // Replaces what the flee weight multiplies (by default EarlyTurnTerm(flee_knots)); nullptr
  // restores the default. Keeps the weight.
  void set_flee_term(std::shared_ptr<const Term> term);
  double flee_weight() const { return -terms_[flee_term_].weight; }

  // Behaviour terms. The id stays valid until RemoveTerm.
  TermId AddTerm(std::shared_ptr<const Term> term, double weight);
  void SetTermWeight(TermId id, double weight);
  void RemoveTerm(TermId id);

  // F of an evaluated path (its collisions, length and arcs are filled in).
  double Cost(const Path& path) const;
  // Bumped by every weight or term change: the planner re-scores its population.
  std::uint64_t version() const { return version_; }

 private:
  struct Weighted {
    std::shared_ptr<const Term> term;
    double weight = 0.0;
  };
  double collision_weight_;
  double arc_weight_;
  double penetration_weight_;
  std::vector<Weighted> terms_;  // removed terms keep their slot with a null term
  TermId flee_term_ = 0;
  std::shared_ptr<const Term> default_flee_term_;
  std::uint64_t version_ = 0;
};

// Fills a path's geometry and collision results, with caches keyed by segment endpoints (and turn
// headings) and the clearance map's version, so that a child that differs from its parent in one
// knot costs about two segment checks.
class Evaluator {
 public:
  Evaluator(const TriangleShape& robot, const FootprintChecker& checker, const ClearanceMap& map);

  // start_heading_rad: the robot's heading, the incoming heading of knot 0.
  void Evaluate(Path& path, double start_heading_rad, const Evaluation& evaluation);
  // A first segment up to this long may be driven backwards when the robot cannot turn onto it
  // where it stands (0: never).
  void set_max_reverse_m(double m) { max_reverse_m_ = m; }

  struct Counters {
    std::uint64_t segment_checks = 0;  // done, not served from the cache
    std::uint64_t segment_hits = 0;
    std::uint64_t turn_checks = 0;
    std::uint64_t turn_hits = 0;
  };
  const Counters& counters() const { return counters_; }

  // The footprint checks, through the same caches (operators use these, so that the child's
  // evaluation finds the segments they looked at already done).
  FootprintChecker::Hits SegmentCollisions(const Vec2& a, const Vec2& b);
  // FootprintChecker::SegmentCollisionsBelow through the cache (a walk cut short is not kept).
  FootprintChecker::Hits SegmentCollisionsBelow(const Vec2& a, const Vec2& b, long bound);
  bool SegmentFree(const Vec2& a, const Vec2& b) { return SegmentCollisions(a, b).runs == 0; }

 private:
  static constexpr int kCacheBits = 13;
  struct SegmentEntry {
    double ax, ay, bx, by;
    std::uint64_t version = 0;  // 0 = empty (map versions start at 1)
    FootprintChecker::Hits hits;
  };
  struct TurnEntry {
    double px, py, h_in, h_out;
    std::uint64_t version = 0;
    bool free = false;
  };
  bool TurnFree(const Vec2& p, double h_in, double h_out);
  double TurnDeficit(const Vec2& p) const;
  // StartFootprint's exact checks, remembered until the map changes: every child of a cycle
  // starts at the robot, and most keep their parent's first knot, so within a tick the same few
  // sweeps were done again for each of them.
  bool StartTurnFree(const Vec2& p, double h_in, double h_out);
  FootprintChecker::Hits StartSegmentHits(const Vec2& a, const Vec2& b, double h,
                                          const FootprintChecker::Hits& hits);
  static constexpr int kStartCacheBits = 8;
  struct StartEntry {
    double k0, k1, k2, k3, k4;    // the inputs
    std::uint64_t version = 0;    // 0 = empty
    bool free = false;            // turns
    FootprintChecker::Hits hits;  // segments
  };

  double apex_m_;
  double max_reverse_m_ = 0.0;
  StartFootprint start_;  // knot 0's checks, where the conservative ones fail
  const FootprintChecker* checker_;
  const ClearanceMap* map_;
  std::vector<SegmentEntry> segments_;
  std::vector<TurnEntry> turns_;
  std::vector<StartEntry> start_turns_;
  std::vector<StartEntry> start_segments_;
  Counters counters_;
};

}  // namespace pe::planner
