#include "agent/behaviour/modes.hpp"

#include <algorithm>
#include <cassert>

namespace pe::behaviour {

void ModeClock::Update(double now_s, int mode) {
  assert(mode >= 0 && static_cast<std::size_t>(mode) < seconds_.size());
  if (started_ && now_s > last_s_) seconds_[static_cast<std::size_t>(current_)] += now_s - last_s_;
  started_ = true;
  last_s_ = std::max(last_s_, now_s);
  current_ = mode;
}

FieldCache::FieldCache(double near_clearance_m) : near_(VisibilityField::Near(near_clearance_m)) {}

bool FieldCache::Update(const OccupancyGrid& belief) {
  if (built_) return near_.Update(belief);  // the full field catches up in Scoring
  // The first belief: one distance transform for both fields.
  full_.Build(belief);
  near_.BuildFrom(full_);
  built_ = true;
  return true;
}

const VisibilityField& FieldCache::Scoring(const OccupancyGrid& belief) {
  assert(built_);
  full_.Update(belief);
  return full_;
}

const SeedCandidates& CandidateCache::Update(const VisibilityField& field, const Vec2& start,
                                             const SeedSettings& settings) {
  const CellIndex c = field.CellOf(start);
  // A fill from a passable cell is that cell's component: the same from anywhere inside it.
  const bool same_field = cands_ && field_ == &field;
  const bool unchanged =
      same_field && generation_ == field.generation() && fingerprint_ == field.fingerprint();
  if (unchanged && !from_own_cell_ && c.x == start_cell_.x && c.y == start_cell_.y) {
    return *cands_;  // a tight start from the same cell on the same map
  }
  if (same_field && from_own_cell_) {
    if (unchanged && reach_->Reachable(c.x, c.y)) return *cands_;
    const bool one_local_change = generation_ + 1 == field.generation() &&
                                  field.last_change_local() &&
                                  field.previous_fingerprint() == fingerprint_;
    if (one_local_change && reach_->Shrink(field, settings.passage_clearance_m) &&
        reach_->Reachable(c.x, c.y)) {
      cands_->Shrink(field, *reach_, settings.seed_clearance_m);
      generation_ = field.generation();
      fingerprint_ = field.fingerprint();
      ++shrunk_;
      return *cands_;
    }
  }
  reach_.emplace(field, start, settings.passage_clearance_m, settings.start_radius_m);
  cands_.emplace(field, *reach_, settings.seed_clearance_m);
  field_ = &field;
  generation_ = field.generation();
  fingerprint_ = field.fingerprint();
  start_cell_ = c;
  // The fill only takes passable cells, so the start cell is in it exactly when it was passable.
  from_own_cell_ = reach_->Reachable(c.x, c.y);
  ++recomputed_;
  return *cands_;
}

}  // namespace pe::behaviour
