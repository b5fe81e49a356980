#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace apfm::plotter {

/// The value at `fraction` (0 the least, 0.5 the median, 1 the largest) of `values`, nearest
/// rank; 0 for none. For the benchmarks' reports.
inline double benchPercentile(std::vector<double> values, double fraction) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const auto at = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(at, values.size() - 1)];
}

}  // namespace apfm::plotter
