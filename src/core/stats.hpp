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

}  // namespace rm
