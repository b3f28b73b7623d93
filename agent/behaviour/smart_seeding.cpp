#include "agent/behaviour/smart_seeding.hpp"

#include <cassert>
#include <cmath>

namespace pe::behaviour {

WatchPoints MakeWatchPoints(const VisibilityField& field, const Vec2& last_sighting,
                            std::span<const Vec2> predicted, const SmartSeedingSettings& smart) {
  WatchPoints w;
  const auto add = [&](const Vec2& p, double weight) {
    const CellIndex c = field.CellOf(p);
    if (field.Blocked(c.x, c.y)) return;
    w.points.push_back(p);
    w.weights.push_back(weight);
  };
  add(last_sighting, 1.0);
  for (const Vec2& p : predicted) add(p, 2.0);
  for (int k = 0; k < smart.ring_points; ++k) {
    const double a = 2.0 * kPi * k / smart.ring_points;
    add(last_sighting + smart.ring_radius_m * Vec2(std::cos(a), std::sin(a)), 1.0);
  }
  return w;
}

double SmartSeedingScore(const VisibilityField& field, const Vec2& seed,
                         std::span<const Vec2> watch_points, std::span<const double> weights,
                         const SeedSettings& settings) {
  assert(watch_points.size() == weights.size());
  double seen = 0.0;
  for (std::size_t i = 0; i < watch_points.size(); ++i) {
    const Vec2 to = watch_points[i] - seed;
    const double len = to.norm();
    if (len > settings.max_range_m) continue;
    if (field.LineOfSight(seed, watch_points[i])) seen += weights[i];
  }
  const double openness = field.Score(seed, settings.rays, settings.max_range_m) /
                          (settings.rays * settings.max_range_m);
  // openness <= 1; scaled below 1 so that it only breaks ties between equal watch-point counts.
  return seen + 0.999 * openness;
}

std::optional<VisibilityChoice> SmartSeeding(
    const VisibilityField& field, const SeedCandidates& candidates, const Vec2& last_sighting,
    std::span<const Vec2> predicted, const SeedSettings& settings,
    const SmartSeedingSettings& smart, std::mt19937_64& rng) {
  const std::vector<Vec2> seeds =
      candidates.InDisc(last_sighting, smart.radius_m, smart.num_seeds, rng);
  if (seeds.empty()) return std::nullopt;
  const WatchPoints watch = MakeWatchPoints(field, last_sighting, predicted, smart);
  std::optional<VisibilityChoice> best;
  for (const Vec2& seed : seeds) {
    const double score = SmartSeedingScore(field, seed, watch.points, watch.weights, settings);
    if (!best || score > best->score) best = VisibilityChoice{seed, score};
  }
  return best;
}

}  // namespace pe::behaviour
