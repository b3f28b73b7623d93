#pragma once
// The robot's own recent trail: where it came from (so free), and which way it has been going.
// The random walk backs off along it; the turn-round watch reads the direction of travel off it.

#include <cstddef>
#include <deque>
#include <optional>

#include "common/geometry.hpp"

namespace pe::agent {

class Trail {
 public:
  // A point is kept every `spacing_m` of travel, the newest `points` of them.
  Trail(double spacing_m, std::size_t points);

  // Every frame: the robot's position.
  void Record(const Vec2& position);
  // Where the robot was at least `distance_m` back along the trail from `position`, if the trail is
  // that long.
  std::optional<Vec2> PointBack(const Vec2& position, double distance_m) const;

 private:
  double spacing_m_;
  std::size_t points_;
  std::deque<Vec2> trail_;  // newest last
};

}  // namespace pe::agent
