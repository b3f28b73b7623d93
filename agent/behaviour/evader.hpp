#pragma once
// The evader's behaviour layer (paper V): go to the goal; flee when the pursuer is in sight and
// closer than the goal; evade to the least visible reachable point once line of sight is broken;
// back to the goal after the pursuer has stayed out of sight for resume_after_s; a bounded random
// walk from any mode when the firmware reports it stuck.
//
// Allowed transitions (and nothing else):
//   go_to_goal -> flee        pursuer in sight and closer than the goal
//   flee       -> evade       pursuer out of sight for sight_lost_s (line of sight broken)
//   evade      -> flee        pursuer in sight again and closer than the goal
//   evade      -> go_to_goal  pursuer out of sight for resume_after_s since the last sighting
//   any        -> random_walk stuck; for random_walk_s, then back to the mode it left
// Flee keeps the goal and sets the flee flag (the planner rewards an immediate turn, docs/DESIGN.md
// section 10). Evade's hiding point (MinVisibility) is re-chosen when unreachable or when new
// obstacles changed its score by more than score_change, at most rechoose_hz; once reached the
// evader stays there until the goal resumes.

#include <array>
#include <random>
#include <string_view>

#include "agent/behaviour/hiding.hpp"
#include "agent/behaviour/modes.hpp"
#include "agent/behaviour/visibility.hpp"

namespace pe::behaviour {

enum class EvaderMode { kGoToGoal = 0, kFlee = 1, kEvade = 2, kRandomWalk = 3 };

struct EvaderSettings {
  SeedSettings seeds;  // evade: 256 seeds x 180 rays of 240 in
  // [0, 100] evade seeds only within this of the evader [m]; 0: anywhere on the belief map
  // (the paper's choice).
  double evade_radius_m = 0.0;
  // Evade hides from where the pursuer can be (agent/behaviour/hiding.hpp): round its last seen
  // position, as far as it can have gone at this speed since [m/s], (0, 20] (the evader's own top
  // speed: it does not know the pursuer's).
  double pursuer_speed_mps = 30 * kMetresPerInch;
  HidingSettings hiding;
  double resume_after_s = 5.0;  // (0, 120] out of sight this long: back to the goal
  double sight_lost_s = 0.25;   // [0, 5] out of sight this long: line of sight is broken
  double rechoose_hz = 2.0;     // (0, 20] at most this many hiding-point choices per second
  double score_change = 0.1;    // (0, 1] relative score change that re-chooses the hiding point
  // [0, 1] a hiding point re-chosen for a score change must beat the kept one by this share
  // (the pursuer's keep_margin): without it the evader swung between two about equal points
  // behind and ahead of it, turning round each time.
  double keep_margin = 0.05;
  double random_walk_s = 3.0;  // (0, 30] length of a random walk
  std::uint64_t seed = 1;      // RNG seed (seed placement)
  // Ablation switch (on in the paper). Off: the evader never flees; a threat sends it straight
  // to evade (go_to_goal -> evade, evade stays evade while the threat lasts).
  bool flee = true;
  // Ablation switch (on in the paper). Off: once sight is broken the evader goes back to its goal
  // (survive: holds) instead of hiding at the least visible point.
  bool evade = true;
  // Intent survive (pe_bench_chase): no goal to reach, only the time limit to last. The evader
  // starts in evade and never resumes the goal: it flees while it sees the pursuer (any sighting
  // is a threat; the goal is only flee's heading) and hides at the least visible point
  // otherwise; with no hiding point it holds.
  bool survive = false;
};

class EvaderBehaviour {
 public:
  // goal: the evader's fixed goal, known from its configuration.
  EvaderBehaviour(const Vec2& goal, const EvaderSettings& settings = {});

  BehaviourOutput Step(const BehaviourInput& in);

  static constexpr std::array<std::string_view, 4> kModeNames = {"go_to_goal", "flee", "evade",
                                                                 "random_walk"};
  std::span<const std::string_view> ModeNames() const { return kModeNames; }
  const std::vector<double>& ModeSeconds() const { return clock_.seconds(); }
  EvaderMode mode() const { return mode_; }
  // The current hiding point (evade), if chosen.
  const std::optional<Vec2>& hiding_point() const { return hide_; }

 private:
  void UpdateHidingPoint(const BehaviourInput& in);
  // The hiding score of p now (lower hides better).
  double HidingScore(const VisibilityField& field, const Vec2& p, double now_s) const;
  WatchPoints Watch(const VisibilityField& field, double now_s) const;
  BehaviourOutput Output() const;

  Vec2 goal_;
  EvaderSettings settings_;
  std::mt19937_64 rng_;
  ModeClock clock_;
  RateLimit rechoose_;
  FieldCache fields_;
  CandidateCache candidates_;
  EvaderMode mode_ = EvaderMode::kGoToGoal;
  EvaderMode mode_before_walk_ = EvaderMode::kGoToGoal;
  double last_seen_s_ = -1.0;
  std::optional<Vec2> last_seen_at_;  // where the pursuer was last seen
  double random_walk_until_s_ = 0.0;
  std::optional<Vec2> hide_;
  double hide_score_ = 0.0;
  bool hiding_ = false;  // at the hiding point, waiting (a declared hold)
};

}  // namespace pe::behaviour
