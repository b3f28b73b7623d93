#include "agent/mode_timer.hpp"

#include <algorithm>

namespace pe::agent {

void ModeTimer::Declare(const std::vector<std::string>& names) {
  for (const std::string& n : names) IndexOf(n);
}

std::size_t ModeTimer::IndexOf(const std::string& mode) {
  for (std::size_t i = 0; i < times_.size(); ++i) {
    if (times_[i].first == mode) return i;
  }
  times_.emplace_back(mode, 0.0);
  return times_.size() - 1;
}

void ModeTimer::Update(double now_s, const std::string& mode) {
  if (started_) times_[current_].second += std::max(0.0, now_s - last_s_);
  current_ = IndexOf(mode);
  started_ = true;
  last_s_ = now_s;
}

double ModeTimer::TimeIn(const std::string& mode) const {
  for (const auto& [name, t] : times_) {
    if (name == mode) return t;
  }
  return 0.0;
}

}  // namespace pe::agent
