#include "core/stats.hpp"

#include <algorithm>
#include <cmath>

namespace rm {

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double sampleSd(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

Proportion proportion(int k, int n) {
  Proportion p;
  if (n <= 0) return p;
  p.value = static_cast<double>(k) / n;
  p.standard_error = std::sqrt(p.value * (1.0 - p.value) / n);
  return p;
}

Interval wilsonInterval(int k, int n, double z) {
  Interval w;
  if (n <= 0) return w;
  const double p = static_cast<double>(k) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  w.low = std::max(0.0, centre - half);
  w.high = std::min(1.0, centre + half);
  return w;
}

}  // namespace rm
