#include "agent/behaviour/hiding.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace pe::behaviour {
namespace {

// Seeds within this angle of the way to the pursuer are towards it: cos(30 deg).
constexpr double kTowardsCos = 0.8660254037844386;

}  // namespace

WatchPoints ThreatWatchPoints(const VisibilityField& field, const Vec2& threat, double reach_m,
                              const HidingSettings& hiding) {
  SmartSeedingSettings ring;
  ring.ring_points = hiding.ring_points;
  ring.ring_radius_m = std::clamp(reach_m, hiding.min_reach_m, hiding.max_reach_m);
  return MakeWatchPoints(field, threat, {}, ring);
}

std::optional<VisibilityChoice> LeastVisibleFrom(
    const VisibilityField& field, const SeedCandidates& candidates, const SeedSettings& settings,
    const WatchPoints& watch, const Vec2& here, const Vec2& threat, std::mt19937_64& rng,
    double radius_m, double threat_reach_m, const std::optional<Vec2>& forward) {
  if (candidates.empty()) return std::nullopt;
  const std::vector<Vec2> seeds = radius_m > 0.0
                                      ? candidates.InDisc(here, radius_m, settings.num_seeds, rng)
                                      : candidates.Uniform(settings.num_seeds, rng);
  const Vec2 to_threat = threat - here;
  const double threat_m = to_threat.norm();
  std::optional<VisibilityChoice> best;
  bool best_first = false;  // the evader reaches `best` before the pursuer can
  bool best_ahead = false;  // `best` lies ahead of the evader
  for (const Vec2& seed : seeds) {
    // Running at the pursuer to hide is no hiding: seeds in a cone towards it are left out.
    const Vec2 to_seed = seed - here;
    const double seed_m = to_seed.norm();
    if (threat_m > 0.0 && seed_m > 0.0 &&
        to_seed.dot(to_threat) > kTowardsCos * seed_m * threat_m) {
      continue;
    }
    // Away from the pursuer (the half-plane beyond the evader) and reached first.
    const bool first =
        to_seed.dot(to_threat) < 0.0 && (seed - threat).norm() - threat_reach_m > seed_m;
    const bool ahead = forward && to_seed.dot(*forward) > 0.0;
    const double score = SmartSeedingScore(field, seed, watch.points, watch.weights, settings);
    // Fewest watch points in sight (the score's whole part) first, then away and reached first,
    // then ahead, then the rest of the score (how open the point is).
    const auto key = [](double s, bool f, bool a) {
      return std::make_tuple(std::floor(s), !f, !a, s);
    };
    if (!best || key(score, first, ahead) < key(best->score, best_first, best_ahead)) {
      best = VisibilityChoice{seed, score};
      best_first = first;
      best_ahead = ahead;
    }
  }
  return best;
}

}  // namespace pe::behaviour
