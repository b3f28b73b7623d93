#include "tools/pe_experiment/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

namespace pe::experiment {

Interval WilsonInterval(int successes, int n) {
  Interval r;
  r.n = n;
  if (n <= 0) {
    r.high = 1.0;
    return r;
  }
  constexpr double z = 1.959963984540054;
  const double p = static_cast<double>(successes) / n;
  const double denom = 1.0 + z * z / n;
  const double centre = (p + z * z / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z * z / (4.0 * n * n)) / denom;
  r.value = p;
  r.low = std::max(0.0, centre - half);
  r.high = std::min(1.0, centre + half);
  return r;
}

Interval MeanInterval(const std::vector<double>& samples) {
  Interval r;
  r.n = static_cast<int>(samples.size());
  if (samples.empty()) return r;
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / r.n;
  r.value = r.low = r.high = mean;
  if (r.n < 2) return r;
  // Percentile bootstrap: unlike a t interval it stays inside the data's range (distances and
  // times are never negative) and assumes no normality. A fixed seed keeps tables reproducible.
  constexpr int kResamples = 4000;
  std::mt19937_64 rng(0x5eed);
  std::uniform_int_distribution<int> pick(0, r.n - 1);
  std::vector<double> means(kResamples);
  for (double& m : means) {
    double sum = 0.0;
    for (int i = 0; i < r.n; ++i) sum += samples[pick(rng)];
    m = sum / r.n;
  }
  std::sort(means.begin(), means.end());
  r.low = means[static_cast<std::size_t>(0.025 * (kResamples - 1))];
  r.high = means[static_cast<std::size_t>(0.975 * (kResamples - 1))];
  return r;
}

}  // namespace pe::experiment
