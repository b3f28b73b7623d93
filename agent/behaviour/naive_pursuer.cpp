#include "agent/behaviour/naive_pursuer.hpp"

namespace pe::behaviour {

NaivePursuerBehaviour::NaivePursuerBehaviour(const NaivePursuerSettings& settings)
    : settings_(settings),
      rng_(settings.seed),
      clock_(kModeNames.size()),
      rechoose_(settings.rechoose_hz),
      fields_(FieldCache::NearClearanceFor(settings.seeds)) {}

BehaviourOutput NaivePursuerBehaviour::Step(const BehaviourInput& in) {
  if (in.other_seen) {
    last_seen_s_ = in.now_s;
    last_seen_ = *in.other_seen;
  }
  const auto finish = [&] {
    clock_.Update(in.now_s, static_cast<int>(mode_));
    return Output();
  };
  if (mode_ == NaivePursuerMode::kRandomWalk) {
    if (in.now_s < random_walk_until_s_) return finish();
    // Decided afresh with a new seed: the old goal may be what trapped us.
    mode_ = NaivePursuerMode::kExplore;
    have_seed_ = false;
  } else if (in.stuck) {
    mode_ = NaivePursuerMode::kRandomWalk;
    random_walk_until_s_ = in.now_s + settings_.random_walk_s;
    return finish();
  }

  const bool in_sight =
      in.other_seen.has_value() ||
      (mode_ == NaivePursuerMode::kPursue && in.now_s - last_seen_s_ < settings_.sight_lost_s);
  if (in_sight) {
    mode_ = NaivePursuerMode::kPursue;
    goal_ = last_seen_;
    have_seed_ = false;
    return finish();
  }
  if (mode_ == NaivePursuerMode::kPursue) mode_ = NaivePursuerMode::kLastSighting;
  if (mode_ == NaivePursuerMode::kLastSighting) {
    goal_ = last_seen_;
    const bool reached =
        in.target_reached || (in.pose.position() - last_seen_).norm() <= settings_.arrive_radius_m;
    if (!reached && !in.target_unreachable) return finish();
    mode_ = NaivePursuerMode::kExplore;
    have_seed_ = false;
  }
  UpdateSeed(in);
  return finish();
}

void NaivePursuerBehaviour::UpdateSeed(const BehaviourInput& in) {
  if (!rechoose_.Ready(in.now_s)) return;
  rechoose_.Fire(in.now_s);
  fields_.Update(in.belief);
  const SeedSettings& ss = settings_.seeds;
  const Vec2 here = in.pose.position();
  const SeedCandidates& cands = candidates_.Update(fields_.field(), here, ss);
  const bool reached =
      have_seed_ && (in.target_reached || (here - *goal_).norm() <= settings_.arrive_radius_m);
  const bool need = !have_seed_ || reached || in.target_unreachable || !cands.Contains(*goal_);
  if (!need) return;
  const std::optional<VisibilityChoice> choice =
      MaxVisibility(fields_.Scoring(in.belief), cands, ss, rng_);
  if (!choice) return;  // nowhere to go on this map: keep the previous goal
  goal_ = choice->point;
  have_seed_ = true;
}

BehaviourOutput NaivePursuerBehaviour::Output() const {
  BehaviourOutput out;
  out.mode = static_cast<int>(mode_);
  out.mode_name = kModeNames[static_cast<std::size_t>(out.mode)];
  out.goal = goal_;
  out.random_walk = mode_ == NaivePursuerMode::kRandomWalk;
  return out;
}

}  // namespace pe::behaviour
