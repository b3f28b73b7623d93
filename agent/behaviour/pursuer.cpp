#include "agent/behaviour/pursuer.hpp"

#include <algorithm>
#include <cmath>

namespace pe::behaviour {

PursuerBehaviour::PursuerBehaviour(const PursuerSettings& settings)
    : settings_(settings),
      rng_(settings.seed),
      clock_(kModeNames.size()),
      rechoose_(settings.rechoose_hz),
      fields_(FieldCache::NearClearanceFor(settings.seeds)) {}

BehaviourOutput PursuerBehaviour::Step(const BehaviourInput& in) {
  now_s_ = in.now_s;
  if (in.other_seen) {
    track_.Add(in.now_s, *in.other_seen);
    last_seen_s_ = in.now_s;
  }
  // Sight counts as kept for sight_lost_s after the last sighting, so a frame without a hit on
  // the evader does not throw the pursuit away.
  const bool in_sight =
      in.other_seen.has_value() ||
      (mode_ == PursuerMode::kPursue && in.now_s - last_seen_s_ < settings_.sight_lost_s);
  const auto finish = [&](std::optional<Prediction> p = std::nullopt) {
    clock_.Update(in.now_s, static_cast<int>(mode_));
    return Output(std::move(p));
  };

  if (mode_ == PursuerMode::kRandomWalk) {
    if (in.now_s < random_walk_until_s_) return finish();
    // Walked enough: decide afresh, with a new seed (the old one may be what trapped us).
    // A walk interrupts smart seeding, it does not restart it: its timeout keeps counting from
    // when sight was lost (restarted, it never ran out while walks came every few seconds).
    const bool was_tracking = last_seen_s_ >= 0.0 && mode_before_walk_ != PursuerMode::kExplore;
    const double searching_since_s = mode_since_s_;
    EnterSearch(was_tracking ? PursuerMode::kSmartSeeding : PursuerMode::kExplore, in.now_s);
    if (was_tracking && mode_before_walk_ == PursuerMode::kSmartSeeding) {
      mode_since_s_ = searching_since_s;
    }
  } else if (in.stuck) {
    mode_before_walk_ = mode_;
    mode_ = PursuerMode::kRandomWalk;
    random_walk_until_s_ = in.now_s + settings_.random_walk_s;
    return finish();
  }

  if (in_sight) {
    mode_ = PursuerMode::kPursue;
    have_seed_ = false;
    if (!settings_.use_prediction) {
      goal_ = track_.last().position;
      return finish();
    }
    std::optional<Prediction> p = PredictMotion(track_, in.pose.position(), settings_.prediction);
    if (p && settings_.intercept && p->pattern != MotionPattern::kStationary) {
      p->point = InterceptPoint(ClassifyTrack(track_, settings_.prediction), in.pose.position(),
                                settings_.own_speed_mps, in.now_s);
      p->distance_m = (p->point - track_.last().position).norm();
    }
    if (p) goal_ = PursueGoal(*p, in.belief);
    return finish(p);
  }
  if (mode_ == PursuerMode::kPursue) EnterSearch(PursuerMode::kSmartSeeding, in.now_s);
  if (mode_ == PursuerMode::kSmartSeeding) {
    const bool reached = have_seed_ && (in.target_reached || (in.pose.position() - *goal_).norm() <=
                                                                 settings_.arrive_radius_m);
    if (reached || in.now_s - mode_since_s_ > settings_.smart_seeding_timeout_s) {
      EnterSearch(PursuerMode::kExplore, in.now_s);
    }
  }
  UpdateSeed(in);
  return finish();
}

BehaviourOutput PursuerBehaviour::Output(std::optional<Prediction> prediction) const {
  BehaviourOutput out;
  out.mode = static_cast<int>(mode_);
  out.mode_name = kModeNames[static_cast<std::size_t>(out.mode)];
  out.goal = goal_;
  out.random_walk = mode_ == PursuerMode::kRandomWalk;
  out.prediction = std::move(prediction);
  return out;
}

void PursuerBehaviour::EnterSearch(PursuerMode mode, double now_s) {
  if (mode == PursuerMode::kSmartSeeding && !settings_.smart_seeding) mode = PursuerMode::kExplore;
  mode_ = mode;
  mode_since_s_ = now_s;
  have_seed_ = false;
  // Until the first smart seed is chosen, head for the last sighting.
  if (mode == PursuerMode::kSmartSeeding && !track_.empty()) goal_ = track_.last().position;
}

void PursuerBehaviour::UpdateSeed(const BehaviourInput& in) {
  if (!rechoose_.Ready(in.now_s)) return;
  rechoose_.Fire(in.now_s);
  const bool map_changed = fields_.Update(in.belief);
  if (settings_.unknown_weight > 0.0) BuildUnknownTable(in.belief);
  const VisibilityField& field = fields_.field();
  const SeedSettings& ss = settings_.seeds;
  const SeedCandidates& cands = candidates_.Update(field, in.pose.position(), ss);

  bool need = !have_seed_ || in.target_unreachable;
  if (have_seed_ && mode_ == PursuerMode::kExplore &&
      (in.target_reached || (in.pose.position() - *goal_).norm() <= settings_.arrive_radius_m)) {
    need = true;
  }
  if (have_seed_ && !need && !cands.Contains(*goal_)) need = true;  // walled off since
  bool may_keep = false;
  if (have_seed_ && !need && map_changed) {
    const double score = Rescore(*goal_);
    if (std::abs(score - seed_score_) > settings_.score_change * std::max(seed_score_, 1e-9)) {
      need = true;
      may_keep = true;
    }
    seed_score_ = score;
  }
  if (!need) return;

  const Vec2 here = in.pose.position();
  std::optional<VisibilityChoice> choice = Choose(cands, in.belief, here);
  if (!choice && mode_ == PursuerMode::kSmartSeeding) {
    // No room around the last sighting: explore instead.
    EnterSearch(PursuerMode::kExplore, in.now_s);
    choice = Choose(cands, in.belief, here);
  }
  if (!choice) return;  // nowhere to go on this map: keep the previous goal
  ++choices_;
  if (may_keep && seed_score_ * (1.0 + settings_.keep_margin) >= choice->score) return;
  goal_ = choice->point;
  seed_score_ = choice->score;
  have_seed_ = true;
}

std::optional<VisibilityChoice> PursuerBehaviour::Choose(const SeedCandidates& cands,
                                                         const OccupancyGrid& belief,
                                                         const Vec2& here) {
  const VisibilityField& field = fields_.Scoring(belief);
  if (mode_ == PursuerMode::kSmartSeeding && !track_.empty()) {
    const std::vector<Vec2> predicted = PredictedPoints(now_s_);
    return SmartSeeding(field, cands, track_.last().position, predicted, settings_.seeds,
                        settings_.smart, rng_);
  }
  // Seeds nearer than explore_min_hop_m lose to every other (a hop that far is always allowed
  // when no farther seed is drawn).
  const double hop2 = settings_.explore_min_hop_m * settings_.explore_min_hop_m;
  const double near_penalty = -1e9;
  if (settings_.unknown_weight <= 0.0 && hop2 <= 0.0) {
    return MaxVisibility(field, cands, settings_.seeds, rng_);
  }
  // ExploreScore for every seed, with the pruned scoring (the same choice, much cheaper).
  std::optional<VisibilityChoice> choice = MaxVisibility(
      field, cands, settings_.seeds, rng_, [this, here, hop2, near_penalty](const Vec2& p) {
        return ((p - here).squaredNorm() < hop2 ? near_penalty : 0.0) +
               (settings_.unknown_weight > 0.0 ? UnknownBonus(p) : 0.0);
      });
  if (choice && choice->score < 0.5 * near_penalty) choice->score -= near_penalty;  // only near
  return choice;
}

void PursuerBehaviour::BuildUnknownTable(const OccupancyGrid& belief) {
  sat_width_ = belief.width();
  sat_height_ = belief.height();
  sat_resolution_m_ = belief.resolution_m();
  sat_origin_ = belief.origin();
  const int w1 = sat_width_ + 1;
  unknown_sat_.assign(static_cast<std::size_t>(w1) * (sat_height_ + 1), 0);
  for (int y = 0; y < sat_height_; ++y) {
    int row = 0;
    for (int x = 0; x < sat_width_; ++x) {
      row += belief.At(x, y) == Cell::kUnknown;
      unknown_sat_[(y + 1) * w1 + x + 1] = unknown_sat_[y * w1 + x + 1] + row;
    }
  }
}

double PursuerBehaviour::UnknownShare(const Vec2& p) const {
  if (unknown_sat_.empty()) return 0.0;
  const double r_cells = settings_.seeds.max_range_m / sat_resolution_m_;
  const double cx = (p.x() - sat_origin_.x()) / sat_resolution_m_;
  const double cy = (p.y() - sat_origin_.y()) / sat_resolution_m_;
  const int x0 = std::clamp(static_cast<int>(cx - r_cells), 0, sat_width_);
  const int x1 = std::clamp(static_cast<int>(cx + r_cells), 0, sat_width_);
  const int y0 = std::clamp(static_cast<int>(cy - r_cells), 0, sat_height_);
  const int y1 = std::clamp(static_cast<int>(cy + r_cells), 0, sat_height_);
  const int w1 = sat_width_ + 1;
  const int unknown = unknown_sat_[y1 * w1 + x1] - unknown_sat_[y0 * w1 + x1] -
                      unknown_sat_[y1 * w1 + x0] + unknown_sat_[y0 * w1 + x0];
  return unknown / (4.0 * r_cells * r_cells);  // of the full window, off-map parts included
}

double PursuerBehaviour::UnknownBonus(const Vec2& p) const {
  const SeedSettings& ss = settings_.seeds;
  return settings_.unknown_weight * ss.rays * ss.max_range_m * UnknownShare(p);
}

double PursuerBehaviour::ExploreScore(const Vec2& p) const {
  const SeedSettings& ss = settings_.seeds;
  return fields_.field().Score(p, ss.rays, ss.max_range_m) + UnknownBonus(p);
}

double PursuerBehaviour::Rescore(const Vec2& target) const {
  const VisibilityField& field = fields_.field();
  if (mode_ == PursuerMode::kSmartSeeding && !track_.empty()) {
    const std::vector<Vec2> predicted = PredictedPoints(now_s_);
    const WatchPoints w =
        MakeWatchPoints(field, track_.last().position, predicted, settings_.smart);
    return SmartSeedingScore(field, target, w.points, w.weights, settings_.seeds);
  }
  return settings_.unknown_weight > 0.0
             ? ExploreScore(target)
             : field.Score(target, settings_.seeds.rays, settings_.seeds.max_range_m);
}

std::vector<Vec2> PursuerBehaviour::PredictedPoints(double now_s) const {
  if (!settings_.use_prediction) return {};
  const MotionModel model = ClassifyTrack(track_, settings_.prediction);
  if (model.pattern == MotionPattern::kUnknown || model.pattern == MotionPattern::kStationary) {
    return {};
  }
  // Where the evader would be by now, and a little later, had it kept to its shape.
  const double since_s = std::max(0.0, now_s - model.t_last_s);
  return {model.PointAhead(model.speed_mps * since_s),
          model.PointAhead(model.speed_mps * (since_s + settings_.prediction.min_time_s))};
}

std::optional<Vec2> PursuerBehaviour::PursueGoal(const Prediction& p,
                                                 const OccupancyGrid& belief) const {
  // A predicted point inside a known obstacle is pulled back towards the last sighting.
  const Vec2 last = track_.last().position;
  for (int k = 10; k >= 0; --k) {
    const Vec2 q = last + (k / 10.0) * (p.point - last);
    const CellIndex c = belief.WorldToCell(q);
    if (!belief.IsOccupied(c.x, c.y)) return q;
  }
  return last;
}

}  // namespace pe::behaviour
