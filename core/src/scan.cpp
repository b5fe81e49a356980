#include "apfm/scan.h"

#include <cmath>

#include "apfm/angles.h"

namespace apfm {

bool Scan::coversFullCircle() const {
  const double covered_deg =
      static_cast<double>(ranges_m.size()) * radToDeg(std::abs(increment_rad));
  return covered_deg >= 360.0 - 1e-9;
}

std::vector<double> cleanRanges(const std::vector<double>& ranges_m, double range_max_m) {
  std::vector<double> out;
  cleanRanges(ranges_m, range_max_m, out);
  return out;
}

void cleanRanges(const std::vector<double>& ranges_m, double range_max_m, std::vector<double>& out) {
  out.resize(ranges_m.size());
  for (std::size_t i = 0; i < ranges_m.size(); ++i) {
    const double r = ranges_m[i];
    // NaN fails every comparison, so it lands on range_max here too.
    out[i] = (r > 0.0 && r <= range_max_m) ? r : range_max_m;
  }
}

}  // namespace apfm
