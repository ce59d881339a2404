#include "core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

double studentT975(int df) {
  if (df < 1) throw std::invalid_argument("studentT975: degrees of freedom must be >= 1");
  // t_{0.975, df}, df = 1..30 (standard tables).
  static constexpr double kTable[30] = {
      12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281,
      2.2010,  2.1788, 2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
      2.0796,  2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (df <= 30) return kTable[df - 1];
  // Cornish-Fisher about the normal quantile z = 1.959964 (Abramowitz & Stegun 26.7.5); at
  // df = 30 it gives 2.04227 against 2.04227 exact.
  const double z = 1.959963985;
  const double z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  const double n = df;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

MeanInterval meanInterval95(const std::vector<double>& x) {
  MeanInterval m;
  m.n = static_cast<int>(x.size());
  m.mean = mean(x);
  m.sd = sampleSd(x);
  m.half_width = m.n < 2 ? std::numeric_limits<double>::quiet_NaN()
                         : studentT975(m.n - 1) * m.sd / std::sqrt(static_cast<double>(m.n));
  return m;
}

}  // namespace rm
