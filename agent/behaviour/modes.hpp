#pragma once
// What the pursuer's and the evader's behaviour state machines see and decide each step, the
// accounting of time per mode (the paper's Fig. 6), and the cached visibility field both use.

#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "agent/behaviour/prediction.hpp"
#include "agent/behaviour/visibility.hpp"
#include "common/geometry.hpp"
#include "common/grid.hpp"

namespace pe::behaviour {

// One behaviour step's input. The behaviour keeps its own sighting track: pass the other robot's
// position in other_seen on every frame in which it is in sight.
struct BehaviourInput {
  double now_s = 0.0;               // sensor time [s]; non-decreasing
  Pose2 pose;                       // own pose
  const OccupancyGrid& belief;      // own belief map (unknown counts as free and transparent)
  std::optional<Vec2> other_seen;   // the other robot's position, when in sight this frame
  bool stuck = false;               // the firmware's stuck detector
  bool target_reached = false;      // the current goal is reached (besides the arrival radius)
  bool target_unreachable = false;  // the planner cannot reach the current goal
};

// One behaviour step's decision.
struct BehaviourOutput {
  int mode = 0;                          // index into the behaviour's ModeNames()
  std::string_view mode_name;            // the same, as a name ("explore", "flee", ...)
  std::optional<Vec2> goal;              // the planner's goal; absent: keep still / no goal yet
  bool flee = false;                     // the planner should reward an immediate turn
  std::optional<Vec2> threat;            // flee: where the pursuer was last seen
  bool random_walk = false;              // reactive wandering overrides the path
  bool hold = false;                     // a deliberate stop (not a stall): waiting in hiding
  std::optional<Prediction> prediction;  // the pursuer's prediction (point, pattern), telemetry
};

// Seconds of sensor time per mode: the time between two updates goes to the mode that was active
// during it.
class ModeClock {
 public:
  explicit ModeClock(std::size_t modes) : seconds_(modes, 0.0) {}
  void Update(double now_s, int mode);
  int current() const { return current_; }
  const std::vector<double>& seconds() const { return seconds_; }

 private:
  std::vector<double> seconds_;
  int current_ = 0;
  bool started_ = false;
  double last_s_ = 0.0;
};

// The visibility fields of the latest belief, brought up to date only when the occupied cells
// changed. The near field (clearance, reachability, candidates, one point's score) follows every
// Update; the full field, whose long ray steps pay off when many seeds are scored, only when it is
// asked for: most re-chooses score no seed, and bringing a full field up to date after a new wall
// costs much more than a near one.
class FieldCache {
 public:
  // The clearance a behaviour's seed settings test cells for.
  static double NearClearanceFor(const SeedSettings& s) {
    return std::max(s.seed_clearance_m, s.passage_clearance_m);
  }
  // near_clearance_m: the largest clearance the near field is asked about.
  explicit FieldCache(double near_clearance_m);
  // Returns true when the occupied cells changed.
  bool Update(const OccupancyGrid& belief);
  const VisibilityField& field() const { return near_; }
  // The full field of `belief` (the one the last Update was given), for scoring many seeds.
  const VisibilityField& Scoring(const OccupancyGrid& belief);

 private:
  VisibilityField near_;
  VisibilityField full_;
  bool built_ = false;
};

// The reachable set and seed candidates for the latest field, recomputed only when the field
// changed or the robot is no longer inside the cached reachable set (a re-choose on an unchanged
// map then costs only the scoring). A local change (new walls seen) shrinks them in place when
// that gives the same sets as a fresh fill.
class CandidateCache {
 public:
  // The candidates for a robot at `start` on `field` (which must outlive the cache's use of it).
  const SeedCandidates& Update(const VisibilityField& field, const Vec2& start,
                               const SeedSettings& settings);
  // The reachable set behind the last candidates (Update first).
  const ReachableSet& reach() const { return *reach_; }
  // How many times the candidates were recomputed in full, and brought up to date in place after
  // a local change of the field; for tests and benchmarks.
  int recomputed() const { return recomputed_; }
  int shrunk() const { return shrunk_; }

 private:
  std::optional<ReachableSet> reach_;
  std::optional<SeedCandidates> cands_;
  const VisibilityField* field_ = nullptr;
  // The field's generation and fingerprint the candidates are for (the generation orders the
  // changes; the fingerprint makes sure a field assigned from another map is not taken for it).
  std::uint64_t generation_ = 0;
  std::uint64_t fingerprint_ = 0;
  CellIndex start_cell_{-1, -1};  // where the robot was (a tight start fills from around it)
  bool from_own_cell_ = false;    // the fill started at the robot's own cell (not a tight start)
  int recomputed_ = 0;
  int shrunk_ = 0;
};

// A rate limit on the passed-in clock: Ready() at most once per period.
class RateLimit {
 public:
  explicit RateLimit(double hz) : period_s_(1.0 / hz) {}
  bool Ready(double now_s) const { return !fired_ || now_s - last_s_ >= period_s_ - 1e-9; }
  void Fire(double now_s) {
    fired_ = true;
    last_s_ = now_s;
  }

 private:
  double period_s_;
  bool fired_ = false;
  double last_s_ = 0.0;
};

}  // namespace pe::behaviour
