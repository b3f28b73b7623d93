#include "agent/behaviour/visibility.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

// Algorithm 3: the seed choice (MaxVisibility, MinVisibility), the reference score and the ray
// directions. The field is built in visibility_field.cpp, rays are marched and scored in
// visibility_march.cpp, and seeds are placed in visibility_seeds.cpp.

namespace pe::behaviour {

double VisibilityScore(const OccupancyGrid& belief, Vec2 p, int rays, double max_range_m) {
  double sum = 0.0;
  for (const Vec2& dir : RayDirections(rays)) sum += pe::CastRay(belief, p, dir, max_range_m);
  return sum;
}

std::vector<Vec2> RayDirections(int rays) {
  assert(rays > 0);
  std::vector<Vec2> dirs;
  dirs.reserve(static_cast<std::size_t>(rays));
  for (int k = 0; k < rays; ++k) {
    const double a = 2.0 * kPi * k / rays;
    dirs.emplace_back(std::cos(a), std::sin(a));
  }
  return dirs;
}

namespace {

// The best seed by `maximise` (else minimise); ties go to the seed drawn first. Seeds that cannot
// beat the best so far are given up part way: exact, the same choice and score as scoring every
// seed in full. Seeds are scored in order of clearance (open seeds first when maximising), which
// tends to find a strong seed early and give up on more of the rest.
std::optional<VisibilityChoice> BestOf(const VisibilityField& field, std::span<const Vec2> seeds,
                                       const SeedSettings& settings, bool maximise,
                                       const SeedBonus& bonus = {}) {
  if (seeds.empty()) return std::nullopt;
  // Built per choice: a few microseconds against the scoring's milliseconds, and no state hidden
  // between calls (a thread_local cache did this before).
  const RayTable table(RayDirections(settings.rays));
  std::vector<std::pair<double, std::size_t>> order;
  order.reserve(seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    const double c = field.ClearanceM(seeds[i]);
    order.emplace_back(maximise ? -c : c, i);
  }
  std::sort(order.begin(), order.end());
  std::optional<VisibilityChoice> best;
  std::size_t best_index = 0;
  for (const auto& [key, i] : order) {
    const double extra = bonus ? bonus(seeds[i]) : 0.0;
    ScoreBounds bounds;
    if (best) (maximise ? bounds.above : bounds.below) = best->score - extra;
    const std::optional<double> rays_sum =
        field.BoundedScore(seeds[i], table, settings.max_range_m, bounds);
    if (!rays_sum) continue;
    const std::optional<double> score = bonus ? *rays_sum + extra : *rays_sum;
    const bool wins = !best || (maximise ? *score > best->score : *score < best->score) ||
                      (*score == best->score && i < best_index);
    if (wins) {
      best = VisibilityChoice{seeds[i], *score};
      best_index = i;
    }
  }
  return best;
}

}  // namespace

std::optional<VisibilityChoice> MaxVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng) {
  const std::vector<Vec2> seeds = candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, /*maximise=*/true);
}

std::optional<VisibilityChoice> MaxVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng,
                                              const SeedBonus& bonus) {
  const std::vector<Vec2> seeds = candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, /*maximise=*/true, bonus);
}

std::optional<VisibilityChoice> MinVisibility(const VisibilityField& field,
                                              const SeedCandidates& candidates,
                                              const SeedSettings& settings, std::mt19937_64& rng,
                                              const Vec2& centre, double radius_m) {
  const std::vector<Vec2> seeds = radius_m > 0.0
                                      ? candidates.InDisc(centre, radius_m, settings.num_seeds, rng)
                                      : candidates.Uniform(settings.num_seeds, rng);
  return BestOf(field, seeds, settings, /*maximise=*/false);
}

}  // namespace pe::behaviour
