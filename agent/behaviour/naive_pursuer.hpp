#pragma once
// A naive pursuer, the baseline of pe_bench_chase: no prediction and no smart seeding. While the
// evader is in sight it heads for where the evader is now (the goal follows every sighting, so
// the planner re-plans towards it each tick); once sight is lost it drives to the last sighting;
// from there (or when that is unreachable) it explores with Algorithm 3 (MaxVisibility: the
// most visible of uniform seeds, no unknown-area bonus); a bounded random walk when stuck.
//
// Transitions (checked in this order each step):
//   any, stuck                            -> random_walk for random_walk_s, then decided afresh
//   evader in sight (or lost < sight_lost_s while pursuing) -> pursue (goal: the sighting)
//   pursue, out of sight sight_lost_s      -> last_sighting (goal: the last sighting)
//   last_sighting, reached or unreachable  -> explore
//   explore (also at the start)            -> explore (goal: the max-visibility seed)
// The explore seed is re-chosen when reached, unreachable or walled off, at most rechoose_hz.

#include <array>
#include <random>
#include <string_view>

#include "agent/behaviour/modes.hpp"
#include "agent/behaviour/visibility.hpp"

namespace pe::behaviour {

enum class NaivePursuerMode { kExplore = 0, kLastSighting = 1, kPursue = 2, kRandomWalk = 3 };

struct NaivePursuerSettings {
  SeedSettings seeds;                            // explore: 256 seeds x 180 rays of 240 in
  double rechoose_hz = 2.0;                      // (0, 20] at most this many seed choices per s
  double arrive_radius_m = 12 * kMetresPerInch;  // (0, 2] a goal is reached within this
  double sight_lost_s = 0.25;                    // [0, 5] out of sight this long: sight is lost
  double random_walk_s = 3.0;                    // (0, 30] length of a random walk
  std::uint64_t seed = 1;                        // RNG seed (seed placement)
};

class NaivePursuerBehaviour {
 public:
  explicit NaivePursuerBehaviour(const NaivePursuerSettings& settings = {});

  BehaviourOutput Step(const BehaviourInput& in);

  static constexpr std::array<std::string_view, 4> kModeNames = {"explore", "last_sighting",
                                                                 "pursue", "random_walk"};
  std::span<const std::string_view> ModeNames() const { return kModeNames; }
  const std::vector<double>& ModeSeconds() const { return clock_.seconds(); }
  NaivePursuerMode mode() const { return mode_; }

 private:
  BehaviourOutput Output() const;
  void UpdateSeed(const BehaviourInput& in);

  NaivePursuerSettings settings_;
  std::mt19937_64 rng_;
  ModeClock clock_;
  RateLimit rechoose_;
  FieldCache fields_;
  CandidateCache candidates_;
  NaivePursuerMode mode_ = NaivePursuerMode::kExplore;
  double last_seen_s_ = -1.0;
  Vec2 last_seen_ = Vec2::Zero();
  double random_walk_until_s_ = 0.0;
  std::optional<Vec2> goal_;
  bool have_seed_ = false;  // goal_ is a chosen explore seed
};

}  // namespace pe::behaviour
