#include "tools/pe_experiment/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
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

double McNemarExactP(int only_a, int only_b) {
  const int n = only_a + only_b;
  if (n <= 0) return 1.0;
  const int k = std::min(only_a, only_b);
  // In logs: C(n, i) / 2^n underflows a double beyond n ~ 1000.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  }
  return std::min(1.0, 2.0 * tail);
}

double Median(std::vector<double> samples) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(samples.begin(), samples.end());
  const std::size_t m = samples.size() / 2;
  return samples.size() % 2 ? samples[m] : 0.5 * (samples[m - 1] + samples[m]);
}

}  // namespace pe::experiment
