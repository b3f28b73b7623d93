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

bool FieldCache::Update(const OccupancyGrid& belief) {
  if (!built_) {
    field_.Build(belief);
    built_ = true;
    return true;
  }
  return field_.Update(belief);
}

const SeedCandidates& CandidateCache::Update(const VisibilityField& field, const Vec2& start,
                                             const SeedSettings& settings) {
  const CellIndex c = field.CellOf(start);
  // A fill from a passable cell is that cell's component: the same from anywhere inside it.
  if (cands_ && field_ == &field && fingerprint_ == field.fingerprint() && from_own_cell_ &&
      reach_->Reachable(c.x, c.y)) {
    return *cands_;
  }
  reach_.emplace(field, start, settings.passage_clearance_m, settings.start_radius_m);
  cands_.emplace(field, *reach_, settings.seed_clearance_m);
  field_ = &field;
  fingerprint_ = field.fingerprint();
  // The fill only takes passable cells, so the start cell is in it exactly when it was passable.
  from_own_cell_ = reach_->Reachable(c.x, c.y);
  ++recomputed_;
  return *cands_;
}

}  // namespace pe::behaviour
