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

/// The median of `values` (the mean of the middle two for an even count); NaN when empty.
double median(std::vector<double> values);

}  // namespace apfm::eval
