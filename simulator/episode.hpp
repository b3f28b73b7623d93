#pragma once
// Episode rules: capture (the pursuer's triangle touches an evader's at any substep), goal (an
// evader's centroid within the goal radius; never under intent: survive), time limit, and abort (a
// robot lost, or a stop).

#include <string>

#include "simulator/world.hpp"

namespace pe::sim {

enum class Outcome { kRunning = 0, kPursuerWon = 1, kEvaderWon = 2, kTimeout = 3, kAborted = 4 };
const char* OutcomeName(Outcome o);  // "running", "pursuer_won", ...

struct EpisodeState {
  Outcome outcome = Outcome::kRunning;
  std::string reason;
  bool over() const { return outcome != Outcome::kRunning; }
};

class EpisodeRules {
 public:
  explicit EpisodeRules(const Scenario& scenario);

  // Judges the world after a substep; `captured` is what World::Substep returned.
  void AfterSubstep(const World& world, bool captured, EpisodeState& state) const;
  // Judges the time limit after a whole tick.
  void AfterTick(double elapsed_s, EpisodeState& state) const;

  double EvaderGoalDistance(const World& world) const;     // first evader's centroid to goal
  double PursuerEvaderDistance(const World& world) const;  // centroid to centroid

 private:
  const Scenario& scenario_;
  int pursuer_;
  int evader_;
};

}  // namespace pe::sim
