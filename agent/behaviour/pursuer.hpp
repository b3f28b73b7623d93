#pragma once
// The pursuer's behaviour layer (paper IV): explore by maximum visibility ("path to seed"),
// pursue with motion prediction while the evader is in sight, smart seeding around the last
// sighting once sight is lost, and a bounded random walk when the firmware reports it stuck.
//
// Transitions (checked in this order each step):
//   any, stuck                      -> random_walk for random_walk_s, then decided afresh
//   evader in sight                 -> pursue (goal: the predicted point, Algorithm 4)
//   pursue, out of sight sight_lost_s -> smart_seeding (goal: the smart seed)
//   smart_seeding, seed reached without sight, or smart_seeding_timeout_s -> explore
//   explore (also at the start, never seen) -> explore (goal: the max-visibility seed)
// Explore and smart seeding re-choose their seed when it is reached (explore), when the planner
// reports it unreachable or it left the reachable set, or when new obstacles changed its score by
// more than score_change; never more often than rechoose_hz (on the passed-in clock).

#include <array>
#include <random>
#include <string_view>

#include "agent/behaviour/modes.hpp"
#include "agent/behaviour/prediction.hpp"
#include "agent/behaviour/smart_seeding.hpp"
#include "agent/behaviour/visibility.hpp"

namespace pe::behaviour {

enum class PursuerMode { kExplore = 0, kSmartSeeding = 1, kPursue = 2, kRandomWalk = 3 };

struct PursuerSettings {
  SeedSettings seeds;             // explore: 256 seeds x 180 rays of 240 in
  SmartSeedingSettings smart;     // 64 seeds within 60 in of the last sighting
  PredictionSettings prediction;  // 2 s window, d_prediction_min = speed x 1 s
  double rechoose_hz = 2.0;       // (0, 20] at most this many seed choices per second
  double arrive_radius_m = 12 * kMetresPerInch;  // (0, 2] a seed is reached within this
  double sight_lost_s = 0.25;                    // [0, 5] out of sight this long: sight is lost
  double score_change = 0.1;              // (0, 1] relative score change that re-chooses the seed
  double keep_margin = 0.05;              // [0, 1] a new seed must beat the kept one by this share
  double smart_seeding_timeout_s = 10.0;  // (0, 120] then explore
  double random_walk_s = 3.0;             // (0, 30] length of a random walk
  std::uint64_t seed = 1;                 // RNG seed (seed placement)
  // [0, 10] explore: weight of the unknown area near a seed (the share of unknown cells within
  // the scanner's range, in units of a full set of rays at full range). In open country every
  // seed's rays saturate at the range, Algorithm 3's sum ties everywhere and the far corners are
  // never visited; this term makes unexplored ground look "more visible", as the paper intends.
  double unknown_weight = 0.5;
  // [0, 100] explore: a new seed lies at least this far from the robot [m]. On a map it has
  // seen all of, the most visible seeds are the ones round the middle where it already stands:
  // arriving, it chose another a few inches off, for ever, and never looked round the corners
  // (the open map, a circling evader out of sight).
  double explore_min_hop_m = 1.5;
  // Ablation switches (both on in the paper). use_prediction off: pursue the last sighting and
  // seed without predicted points. smart_seeding off: explore (uniform seeds) once sight is lost.
  bool use_prediction = true;
  bool smart_seeding = true;
  // In sight, head for the intercept point on the predicted shape (InterceptPoint) at this own
  // speed [m/s] instead of the paper's d_prediction ahead; false: the paper's rule.
  bool intercept = true;
  double own_speed_mps = 30 * kMetresPerInch;
};

class PursuerBehaviour {
 public:
  explicit PursuerBehaviour(const PursuerSettings& settings = {});

  BehaviourOutput Step(const BehaviourInput& in);

  static constexpr std::array<std::string_view, 4> kModeNames = {"explore", "smart_seeding",
                                                                 "pursue", "random_walk"};
  std::span<const std::string_view> ModeNames() const { return kModeNames; }
  // Seconds spent in each mode, indexed as ModeNames() (Fig. 6).
  const std::vector<double>& ModeSeconds() const { return clock_.seconds(); }
  PursuerMode mode() const { return mode_; }
  const SightingTrack& track() const { return track_; }
  // How many seed choices (Algorithm 3 runs) were made; for tests and telemetry.
  int choices() const { return choices_; }

 private:
  BehaviourOutput Output(std::optional<Prediction> prediction = std::nullopt) const;
  void EnterSearch(PursuerMode mode, double now_s);
  // Chooses or re-chooses the explore / smart seed when due and allowed.
  void UpdateSeed(const BehaviourInput& in);
  std::optional<VisibilityChoice> Choose(const SeedCandidates& cands, const OccupancyGrid& belief,
                                         const Vec2& here);
  double Rescore(const Vec2& target) const;
  // Algorithm 3's score plus the unknown-area term (explore mode).
  double ExploreScore(const Vec2& p) const;
  double UnknownBonus(const Vec2& p) const;  // the unknown-area term of ExploreScore
  // Summed-area table of the belief's unknown cells, rebuilt at each re-choose.
  void BuildUnknownTable(const OccupancyGrid& belief);
  double UnknownShare(const Vec2& p) const;
  std::vector<Vec2> PredictedPoints(double now_s) const;
  std::optional<Vec2> PursueGoal(const Prediction& p, const OccupancyGrid& belief) const;

  PursuerSettings settings_;
  std::vector<int> unknown_sat_;  // (width + 1) x (height + 1)
  int sat_width_ = 0;
  int sat_height_ = 0;
  double sat_resolution_m_ = 1.0;
  Vec2 sat_origin_ = Vec2::Zero();
  std::mt19937_64 rng_;
  ModeClock clock_;
  RateLimit rechoose_;
  FieldCache fields_;
  CandidateCache candidates_;
  SightingTrack track_;
  PursuerMode mode_ = PursuerMode::kExplore;
  PursuerMode mode_before_walk_ = PursuerMode::kExplore;
  double now_s_ = 0.0;
  double last_seen_s_ = -1.0;
  double mode_since_s_ = 0.0;
  double random_walk_until_s_ = 0.0;
  std::optional<Vec2> goal_;
  bool have_seed_ = false;  // goal_ is a chosen seed (not an interim goal)
  double seed_score_ = 0.0;
  int choices_ = 0;
};

}  // namespace pe::behaviour
