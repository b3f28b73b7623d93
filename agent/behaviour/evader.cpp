#include "agent/behaviour/evader.hpp"

#include <algorithm>
#include <cmath>

namespace pe::behaviour {

EvaderBehaviour::EvaderBehaviour(const Vec2& goal, const EvaderSettings& settings)
    : goal_(goal),
      settings_(settings),
      rng_(settings.seed),
      clock_(kModeNames.size()),
      rechoose_(settings.rechoose_hz),
      fields_(FieldCache::NearClearanceFor(settings.seeds)) {
  if (settings_.survive) mode_ = mode_before_walk_ = EvaderMode::kEvade;
}

BehaviourOutput EvaderBehaviour::Step(const BehaviourInput& in) {
  if (in.other_seen) {
    last_seen_s_ = in.now_s;
    last_seen_at_ = *in.other_seen;
  }
  const auto finish = [&] {
    clock_.Update(in.now_s, static_cast<int>(mode_));
    return Output();
  };
  if (mode_ == EvaderMode::kRandomWalk) {
    if (in.now_s < random_walk_until_s_) return finish();
    mode_ = mode_before_walk_;
    hide_.reset();  // the hiding point may be what trapped us
  } else if (in.stuck) {
    mode_before_walk_ = mode_;
    mode_ = EvaderMode::kRandomWalk;
    random_walk_until_s_ = in.now_s + settings_.random_walk_s;
    return finish();
  }

  const Vec2 here = in.pose.position();
  // "He has seen me too": flee when the pursuer is in sight and nearer than the goal.
  const bool threat = in.other_seen &&
                      (settings_.survive || (*in.other_seen - here).norm() < (goal_ - here).norm());
  const double unseen_s = last_seen_s_ < 0.0 ? 1e300 : in.now_s - last_seen_s_;
  switch (mode_) {
    case EvaderMode::kGoToGoal:
      if (threat && (settings_.flee || settings_.evade)) {
        mode_ = settings_.flee ? EvaderMode::kFlee : EvaderMode::kEvade;
        hide_.reset();
      }
      break;
    case EvaderMode::kFlee:
      if (!in.other_seen && unseen_s >= settings_.sight_lost_s) {
        mode_ = settings_.evade ? EvaderMode::kEvade : EvaderMode::kGoToGoal;
        hide_.reset();
      }
      break;
    case EvaderMode::kEvade:
      if (threat && settings_.flee) {
        mode_ = EvaderMode::kFlee;
      } else if (threat) {
        // Flee is off: keep hiding; the unseen time restarts from this sighting.
      } else if (!settings_.survive && unseen_s >= settings_.resume_after_s) {
        mode_ = EvaderMode::kGoToGoal;
        hide_.reset();
      }
      break;
    case EvaderMode::kRandomWalk:
      break;
  }
  if (mode_ == EvaderMode::kEvade) UpdateHidingPoint(in);
  // Waiting at the hiding point is a declared hold, not a stall.
  hiding_ = mode_ == EvaderMode::kEvade && hide_ && in.target_reached;
  return finish();
}

WatchPoints EvaderBehaviour::Watch(const VisibilityField& field, double now_s) const {
  const double since_s = last_seen_s_ < 0.0 ? 0.0 : now_s - last_seen_s_;
  return ThreatWatchPoints(field, *last_seen_at_, settings_.pursuer_speed_mps * since_s,
                           settings_.hiding);
}

double EvaderBehaviour::HidingScore(const VisibilityField& field, const Vec2& p,
                                    double now_s) const {
  const SeedSettings& ss = settings_.seeds;
  if (!last_seen_at_) return field.Score(p, ss.rays, ss.max_range_m);
  const WatchPoints w = Watch(field, now_s);
  return SmartSeedingScore(field, p, w.points, w.weights, ss);
}

void EvaderBehaviour::UpdateHidingPoint(const BehaviourInput& in) {
  if (!rechoose_.Ready(in.now_s)) return;
  rechoose_.Fire(in.now_s);
  const bool map_changed = fields_.Update(in.belief);
  const VisibilityField& field = fields_.field();
  const SeedSettings& ss = settings_.seeds;
  const Vec2 here = in.pose.position();
  const SeedCandidates& cands = candidates_.Update(field, here, ss);
  bool need = !hide_ || in.target_unreachable || !cands.Contains(*hide_);
  bool may_keep = false;
  if (!need && map_changed) {
    const double score = HidingScore(field, *hide_, in.now_s);
    need = std::abs(score - hide_score_) > settings_.score_change * std::max(hide_score_, 1e-9);
    may_keep = need;
    hide_score_ = score;
  }
  if (!need) return;
  const VisibilityField& scoring = fields_.Scoring(in.belief);
  std::optional<VisibilityChoice> choice;
  if (last_seen_at_) {
    const double since_s = in.now_s - last_seen_s_;
    choice = LeastVisibleFrom(scoring, cands, ss, Watch(scoring, in.now_s), here, *last_seen_at_,
                              rng_, settings_.evade_radius_m, settings_.pursuer_speed_mps * since_s,
                              Vec2(std::cos(in.pose.theta), std::sin(in.pose.theta)));
  } else {
    choice = MinVisibility(scoring, cands, ss, rng_, here, settings_.evade_radius_m);
  }
  if (!choice) return;  // nowhere to hide: keep heading for the goal
  if (may_keep && choice->score >= hide_score_ * (1.0 - settings_.keep_margin)) return;
  hide_ = choice->point;
  hide_score_ = choice->score;
}

BehaviourOutput EvaderBehaviour::Output() const {
  BehaviourOutput out;
  out.mode = static_cast<int>(mode_);
  out.mode_name = kModeNames[static_cast<std::size_t>(out.mode)];
  const EvaderMode acting = mode_ == EvaderMode::kRandomWalk ? mode_before_walk_ : mode_;
  if (acting == EvaderMode::kEvade && hide_) {
    out.goal = *hide_;
  } else if (!settings_.survive || acting != EvaderMode::kEvade) {
    out.goal = goal_;  // survive: still the flee's heading; evade with nowhere to hide holds
  }
  out.flee = mode_ == EvaderMode::kFlee;
  if (out.flee) out.threat = last_seen_at_;
  out.random_walk = mode_ == EvaderMode::kRandomWalk;
  out.hold = hiding_;
  return out;
}

}  // namespace pe::behaviour
