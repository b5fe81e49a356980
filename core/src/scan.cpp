#include "apfm/scan.h"

#include <cmath>

#include "apfm/angles.h"
#include "hot_loop.h"

namespace apfm {

bool Scan::coversFullCircle() const {
  const double covered_deg =
      static_cast<double>(ranges_m.size()) * radToDeg(std::abs(increment_rad));
  // 0.001 deg admits a ROS LaserScan's float32 increment (2*pi/N rounded to float).
  return covered_deg >= 360.0 - 1e-3;
}

std::vector<double> cleanRanges(const std::vector<double>& ranges_m, double range_max_m) {
  std::vector<double> out;
  cleanRanges(ranges_m, range_max_m, out);
  return out;
}

APFM_HOT_LOOP void cleanRanges(const std::vector<double>& ranges_m, double range_max_m,
                               std::vector<double>& out) {
  const std::size_t n = ranges_m.size();
  out.resize(n);
  const double* in = ranges_m.data();
  double* o = out.data();
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) {
    const double r = in[i];
    // NaN fails every comparison, so it lands on range_max here too.
    o[i] = ((r > 0.0) & (r <= range_max_m)) ? r : range_max_m;
  }
}

}  // namespace apfm
