// Small statistics used in summaries.
#pragma once

#include <vector>

namespace rm {

double mean(const std::vector<double>& x);      // 0 for an empty sample
double sampleSd(const std::vector<double>& x);  // n-1 denominator; 0 for n < 2

struct Proportion {
  double value = 0;           // k / n (0 when n = 0)
  double standard_error = 0;  // binomial: sqrt(p (1-p) / n)
};
Proportion proportion(int k, int n);

// Wilson score interval for k successes in n trials at normal quantile z (1.96: 95 %). Unlike
// p +- z SE it stays honest at k = 0, k = n and small n; n = 0 gives [0, 1].
struct Interval {
  double low = 0, high = 1;
};
Interval wilsonInterval(int k, int n, double z = 1.96);

// Student's t quantile t_{0.975, df}: the factor of a two-sided 95 % interval on a mean from a
// sample of df + 1 values. Exact to 4 digits (a table) for df <= 30, beyond it the
// Cornish-Fisher expansion to df^-3 (error below 1e-4). Throws std::invalid_argument for
// df < 1.
double studentT975(int df);

// The mean of a sample and its two-sided 95 % confidence interval, mean +- t_{0.975, n-1}
// sd / sqrt(n): the interval between independent runs of a campaign. n < 2 gives no interval
// (half_width NaN).
struct MeanInterval {
  int n = 0;
  double mean = 0;        // 0 for an empty sample
  double sd = 0;          // n-1 denominator; 0 for n < 2
  double half_width = 0;  // of the 95 % interval; NaN for n < 2
};
MeanInterval meanInterval95(const std::vector<double>& x);

}  // namespace rm
