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

}  // namespace rm
