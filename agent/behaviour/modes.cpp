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
  if (built_ && field_.width() == belief.width() && field_.height() == belief.height() &&
      field_.fingerprint() == OccupancyFingerprint(belief)) {
    return false;
  }
  field_.Build(belief);
  built_ = true;
  return true;
}

}  // namespace pe::behaviour
