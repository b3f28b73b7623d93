#include "simulator/episode.hpp"

#include <sstream>

namespace pe::sim {

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kRunning:
      return "running";
    case Outcome::kPursuerWon:
      return "pursuer_won";
    case Outcome::kEvaderWon:
      return "evader_won";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kAborted:
      return "aborted";
  }
  return "aborted";
}

EpisodeRules::EpisodeRules(const Scenario& scenario)
    : scenario_(scenario),
      pursuer_(scenario.pursuer_index()),
      evader_(scenario.first_evader_index()) {}

void EpisodeRules::AfterSubstep(const World& world, bool captured, EpisodeState& state) const {
  if (state.over()) return;
  if (captured) {
    state.outcome = Outcome::kPursuerWon;
    state.reason = "the pursuer touched the evader";
    return;
  }
  if (scenario_.intent == EvaderIntent::kSurvive) return;  // no goal win: last the time limit
  for (int i = 0; i < world.num_robots(); ++i) {
    if (scenario_.robots[static_cast<std::size_t>(i)].role != Role::kEvader) continue;
    if ((world.robot(i).pose.position() - scenario_.goal.position).norm() <=
        scenario_.goal.radius_m) {
      state.outcome = Outcome::kEvaderWon;
      state.reason =
          "evader " + scenario_.robots[static_cast<std::size_t>(i)].id + " reached the goal";
      return;
    }
  }
}

void EpisodeRules::AfterTick(double elapsed_s, EpisodeState& state) const {
  if (state.over()) return;
  if (elapsed_s >= scenario_.time_limit_s - 1e-9) {
    std::ostringstream r;
    r << "time limit of " << scenario_.time_limit_s << " s reached";
    state.outcome = Outcome::kTimeout;
    state.reason = r.str();
  }
}

double EpisodeRules::EvaderGoalDistance(const World& world) const {
  return (world.robot(evader_).pose.position() - scenario_.goal.position).norm();
}

double EpisodeRules::PursuerEvaderDistance(const World& world) const {
  return (world.robot(evader_).pose.position() - world.robot(pursuer_).pose.position()).norm();
}

}  // namespace pe::sim
