#pragma once
// The random walk (paper IV, after Brooks): the fallback of a robot the stuck detector found
// stuck. A fresh walk first backs off along the robot's own trail (where it came from, so free: a
// robot wedged in a dead end too narrow to turn in gets out the way it came in), then holds random
// headings for 1-3 s each. Seeded, on the passed-in sensor clock.

#include <cstdint>
#include <optional>
#include <random>

#include "agent/diff_drive.hpp"
#include "agent/reactive/trail.hpp"
#include "common/geometry.hpp"

namespace pe::agent {

class RandomWalk {
 public:
  RandomWalk(const DriveGeometry& geometry, std::uint64_t seed);

  // The walk's command at now_s; the first call after Reset() starts a fresh walk, backing off
  // along `trail` (recorded every frame, walking or not).
  Twist Step(const Pose2& pose, double now_s, const Trail& trail);
  // The next Step starts a fresh walk (with a new heading).
  void Reset() { change_s_ = -1.0; }
  // Backing off: a reverse move, about which the front range sensors say nothing.
  bool backing_up() const { return backing_up_; }

 private:
  DriveGeometry geometry_;
  std::mt19937_64 rng_;
  double heading_rad_ = 0.0;
  double change_s_ = -1.0;  // when to draw the next random heading (< 0: walk not started)
  bool backing_up_ = false;
  std::optional<Vec2> back_up_to_;  // the trail point the walk backs off to
};

}  // namespace pe::agent
