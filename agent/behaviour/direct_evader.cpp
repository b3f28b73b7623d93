#include "agent/behaviour/direct_evader.hpp"

#include <algorithm>
#include <cmath>

namespace pe::behaviour {

DirectEvaderBehaviour::DirectEvaderBehaviour(std::optional<Vec2> goal,
                                             const DirectEvaderSettings& settings)
    : goal_(goal), settings_(settings), clock_(kModeNames.size()) {}

BehaviourOutput DirectEvaderBehaviour::Step(const BehaviourInput& in) {
  const auto finish = [&] {
    clock_.Update(in.now_s, static_cast<int>(mode_));
    return Output();
  };
  if (in.other_seen) {
    last_seen_s_ = in.now_s;
    // Re-aimed at each sighting only, so that between sightings it keeps one straight line.
    away_ = AwayGoal(in.pose.position(), *in.other_seen);
  }
  if (mode_ == DirectEvaderMode::kRandomWalk) {
    if (in.now_s < random_walk_until_s_) return finish();
    mode_ = mode_before_walk_;
  } else if (in.stuck) {
    mode_before_walk_ = mode_;
    mode_ = DirectEvaderMode::kRandomWalk;
    random_walk_until_s_ = in.now_s + settings_.random_walk_s;
    return finish();
  }
  const bool running = last_seen_s_ >= 0.0 && in.now_s - last_seen_s_ <= settings_.run_after_s;
  mode_ = running ? DirectEvaderMode::kRunAway : DirectEvaderMode::kGoToGoal;
  return finish();
}

Vec2 DirectEvaderBehaviour::AwayGoal(const Vec2& here, const Vec2& threat) const {
  Vec2 dir = here - threat;
  if (dir.norm() < 1e-9) dir = Vec2(1.0, 0.0);  // on top of us: any way is away
  dir.normalize();
  const Vec2 lo = settings_.world_min + Vec2::Constant(settings_.margin_m);
  const Vec2 hi = settings_.world_max - Vec2::Constant(settings_.margin_m);
  double t = settings_.run_m;
  for (int k = 0; k < 2; ++k) {
    if (dir[k] > 1e-12) t = std::min(t, (hi[k] - here[k]) / dir[k]);
    if (dir[k] < -1e-12) t = std::min(t, (lo[k] - here[k]) / dir[k]);
  }
  return here + std::max(0.0, t) * dir;
}

BehaviourOutput DirectEvaderBehaviour::Output() const {
  BehaviourOutput out;
  out.mode = static_cast<int>(mode_);
  out.mode_name = kModeNames[static_cast<std::size_t>(out.mode)];
  const DirectEvaderMode acting =
      mode_ == DirectEvaderMode::kRandomWalk ? mode_before_walk_ : mode_;
  out.goal = acting == DirectEvaderMode::kRunAway ? std::optional<Vec2>(away_) : goal_;
  out.random_walk = mode_ == DirectEvaderMode::kRandomWalk;
  return out;
}

}  // namespace pe::behaviour
