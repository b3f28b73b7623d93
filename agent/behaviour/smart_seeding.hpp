#pragma once
// Smart seeding (paper IV-A): where the pursuer goes to see the evader again once sight is lost.
// The evader's evade scores its hiding points with the same watch points (hiding.hpp).

#include <optional>
#include <random>
#include <span>
#include <vector>

#include "agent/behaviour/visibility.hpp"
#include "common/geometry.hpp"

namespace pe::behaviour {

// Smart seeding (paper IV-A). "Most likely to see the evader again" is defined as: the number of
// watch points the seed has a clear line of sight to within max_range_m, where the watch points
// are the last sighting, the predicted positions of the evader (if any), and `ring_points` points
// on a circle of ring_radius_m around the last sighting (where the evader may have gone since),
// leaving out watch points in occupied cells. Predicted points count twice (the track says the
// evader is heading there). Ties are broken by the seed's plain visibility score divided by
// rays * max_range_m (so it adds less than 1): among seeds that see the same watch points, the
// more open one wins.
struct SmartSeedingSettings {
  double radius_m = 60 * kMetresPerInch;       // (0, 10] seeds within this of the last sighting
  int num_seeds = 64;                          // [1, 4096]
  double ring_radius_m = 30 * kMetresPerInch;  // (0, 10]
  int ring_points = 8;                         // [0, 64]
};

double SmartSeedingScore(const VisibilityField& field, const Vec2& seed,
                         std::span<const Vec2> watch_points, std::span<const double> weights,
                         const SeedSettings& settings);

// Watch points and weights for SmartSeedingScore (see above).
struct WatchPoints {
  std::vector<Vec2> points;
  std::vector<double> weights;
};
WatchPoints MakeWatchPoints(const VisibilityField& field, const Vec2& last_sighting,
                            std::span<const Vec2> predicted, const SmartSeedingSettings& smart);

// Seeds in the disc around the last sighting, scored by SmartSeedingScore; nullopt when no
// candidate cell lies in the disc.
std::optional<VisibilityChoice> SmartSeeding(
    const VisibilityField& field, const SeedCandidates& candidates, const Vec2& last_sighting,
    std::span<const Vec2> predicted, const SeedSettings& settings,
    const SmartSeedingSettings& smart, std::mt19937_64& rng);

}  // namespace pe::behaviour
