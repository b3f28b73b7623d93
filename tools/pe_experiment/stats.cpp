#include "tools/pe_experiment/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pe::experiment {
namespace {

// Two-sided 97.5 % quantile of Student's t with `dof` degrees of freedom.
double TQuantile975(int dof) {
  static constexpr double kTable[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                      2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                      2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                      2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (dof <= 30) return kTable[std::max(dof, 1) - 1];
  if (dof <= 60) return 2.042 + (2.000 - 2.042) * (dof - 30) / 30.0;
  if (dof <= 120) return 2.000 + (1.980 - 2.000) * (dof - 60) / 60.0;
  return 1.960;
}

}  // namespace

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
  double ss = 0.0;
  for (double s : samples) ss += (s - mean) * (s - mean);
  const double half = TQuantile975(r.n - 1) * std::sqrt(ss / (r.n - 1)) / std::sqrt(r.n);
  r.low = mean - half;
  r.high = mean + half;
  return r;
}

}  // namespace pe::experiment
