#pragma once

#include <vector>

namespace apfm::eval {

/// A proportion with its 95% Wilson score interval.
struct Proportion {
  double rate = 0.0;  ///< successes / trials (0 with no trial)
  double low = 0.0;
  double high = 0.0;
};

/// The Wilson score interval at z = 1.959964 (95%): better than the normal interval for small
/// samples and rates near 0 or 1, and never outside [0, 1].
Proportion wilson(int successes, int trials);

/// A mean with its 95% interval.
struct MeanInterval {
  double mean = 0.0;  ///< NaN with no value
  double low = 0.0;   ///< equal to the mean with one value (no spread to estimate)
  double high = 0.0;
};

/// The mean of `values` with its 95% Student-t interval, mean +- t(0.975, n - 1) s / sqrt(n)
/// (s the sample standard deviation): the interval of a benchmark's mean score over its worlds.
MeanInterval meanInterval(const std::vector<double>& values);

/// The median of `values` (the mean of the middle two for an even count); NaN when empty.
double median(std::vector<double> values);

}  // namespace apfm::eval
