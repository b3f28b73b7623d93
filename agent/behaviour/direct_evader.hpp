#pragma once
// A direct evader, a baseline of pe_bench_chase: no flee and no evade. While it sees the pursuer,
// and for run_after_s after the last sighting, it runs straight away from where it last saw the
// pursuer (the goal is set far along that direction, inside the map; the planner and Algorithm 2
// still steer round obstacles); otherwise it heads for its goal, or holds with no goal
// (intent survive). A bounded random walk when the firmware reports it stuck.
//
// Transitions:
//   go_to_goal -> run_away     pursuer in sight
//   run_away   -> go_to_goal   pursuer out of sight for run_after_s
//   any        -> random_walk  stuck; for random_walk_s, then back to the mode it left

#include <array>
#include <optional>
#include <string_view>

#include "agent/behaviour/modes.hpp"

namespace pe::behaviour {

enum class DirectEvaderMode { kGoToGoal = 0, kRunAway = 1, kRandomWalk = 2 };

struct DirectEvaderSettings {
  double run_after_s = 3.0;                 // [0, 60] keeps running this long after a sighting
  double run_m = 240.0 * kMetresPerInch;    // (0, 100] how far ahead the away goal is set
  double random_walk_s = 3.0;               // (0, 30] length of a random walk
  Vec2 world_min = Vec2::Zero();            // the map's bounds (the away goal stays inside,
  Vec2 world_max = Vec2(15.24, 15.24);      //   `margin_m` from the edges)
  double margin_m = 12.0 * kMetresPerInch;  // [0, 1] the robot's circumradius
};

class DirectEvaderBehaviour {
 public:
  // goal: the evader's goal; nullopt: hold still when not running (intent survive).
  DirectEvaderBehaviour(std::optional<Vec2> goal, const DirectEvaderSettings& settings = {});

  BehaviourOutput Step(const BehaviourInput& in);

  static constexpr std::array<std::string_view, 3> kModeNames = {"go_to_goal", "run_away",
                                                                 "random_walk"};
  std::span<const std::string_view> ModeNames() const { return kModeNames; }
  const std::vector<double>& ModeSeconds() const { return clock_.seconds(); }
  DirectEvaderMode mode() const { return mode_; }

 private:
  BehaviourOutput Output() const;
  // The point run_m from `here` straight away from `threat`, shortened to stay inside the map.
  Vec2 AwayGoal(const Vec2& here, const Vec2& threat) const;

  std::optional<Vec2> goal_;
  DirectEvaderSettings settings_;
  ModeClock clock_;
  DirectEvaderMode mode_ = DirectEvaderMode::kGoToGoal;
  DirectEvaderMode mode_before_walk_ = DirectEvaderMode::kGoToGoal;
  double last_seen_s_ = -1.0;
  double random_walk_until_s_ = 0.0;
  Vec2 away_ = Vec2::Zero();
};

}  // namespace pe::behaviour
