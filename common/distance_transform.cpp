#include "common/distance_transform.hpp"

#include <cassert>
#include <cmath>
#include <limits>

namespace pe {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// d[q] = min over p of (q - p)^2 + f[p]. v and z are scratch of sizes n and n + 1.
void LowerEnvelope(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                   std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    double s = -kInf;
    while (k >= 0) {
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf : s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = kInf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

}  // namespace

std::vector<float> DistanceToSites(std::span<const std::uint8_t> site, int width, int height) {
  assert(width >= 0 && height >= 0 &&
         site.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const std::size_t w = static_cast<std::size_t>(width);
  const std::size_t n = std::max(width, height);
  std::vector<double> sq(site.size());
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  // Columns first, then rows.
  f.resize(static_cast<std::size_t>(height));
  d.resize(f.size());
  for (int x = 0; x < width; ++x) {
    for (int y = 0; y < height; ++y) f[y] = site[y * w + x] ? 0.0 : kInf;
    LowerEnvelope(f, d, v, z);
    for (int y = 0; y < height; ++y) sq[y * w + x] = d[y];
  }
  f.resize(w);
  d.resize(w);
  std::vector<float> out(site.size());
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) f[x] = sq[y * w + x];
    LowerEnvelope(f, d, v, z);
    for (int x = 0; x < width; ++x) out[y * w + x] = static_cast<float>(std::sqrt(d[x]));
  }
  return out;
}

}  // namespace pe
