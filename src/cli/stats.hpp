// Sample statistics for outcomes judged over seeds (docs/performance.md §7): the mean and its
// 95 % confidence interval (Student's t).
#pragma once

#include <vector>

#include "cli/json.hpp"

namespace feedsim::cli {

struct Interval {
  double mean = 0.0, lo = 0.0, hi = 0.0;  // lo = hi = mean for one value; NaN for none
};

// The mean of `values` with its two-sided 95 % confidence interval, mean ± t(0.975, n-1) s/sqrt(n).
Interval meanInterval(const std::vector<double>& values);
// An interval as {"mean", "lo", "hi"}, null where not finite (no values).
Json intervalJson(const Interval& interval);
// intervalJson(meanInterval(values)).
Json intervalJson(const std::vector<double>& values);

}  // namespace feedsim::cli
