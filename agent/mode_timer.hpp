#pragma once
// Accounts sensor time per behaviour mode (the paper's Fig. 6): the time between two updates
// goes to the mode that was active during it.

#include <string>
#include <utility>
#include <vector>

namespace pe::agent {

class ModeTimer {
 public:
  // Lists the modes up front (they show with 0 s until used).
  void Declare(const std::vector<std::string>& names);
  // Credits now_s - last update to the previous mode, then makes `mode` current.
  void Update(double now_s, const std::string& mode);

  const std::vector<std::pair<std::string, double>>& times() const { return times_; }
  double TimeIn(const std::string& mode) const;

 private:
  std::size_t IndexOf(const std::string& mode);
  std::vector<std::pair<std::string, double>> times_;
  std::size_t current_ = 0;
  bool started_ = false;
  double last_s_ = 0.0;
};

}  // namespace pe::agent
