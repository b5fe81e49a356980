#include "apfm/scan.h"

#include <cmath>
#include <cstdio>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "hot_loop.h"

namespace apfm {
namespace {

std::string numberText(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

bool Scan::coversFullCircle() const {
  const double covered_deg =
      static_cast<double>(ranges_m.size()) * radToDeg(std::abs(increment_rad));
  // 0.001 deg admits a ROS LaserScan's float32 increment (2*pi/N rounded to float).
  return covered_deg >= 360.0 - 1e-3;
}

std::string scanBoundsProblem(double angle_min_deg, double increment_deg, std::size_t beams) {
  const double inc = std::abs(increment_deg);
  if (!(inc >= kMinScanIncrementDeg && inc <= kMaxScanIncrementDeg)) {
    return "angle_increment_deg must be from " + numberText(kMinScanIncrementDeg) + " to " +
           numberText(kMaxScanIncrementDeg) + " degrees in size, is " + numberText(increment_deg);
  }
  if (!(std::abs(angle_min_deg) <= kMaxScanAngleDeg)) {
    return "angle_min_deg must be within +-" + numberText(kMaxScanAngleDeg) + " degrees, is " +
           numberText(angle_min_deg);
  }
  if (beams > kMaxScanBeams) {
    return "a scan has at most " + std::to_string(kMaxScanBeams) + " beams, this one " +
           std::to_string(beams);
  }
  return {};
}

void checkScanBounds(const Scan& scan) {
  const std::string problem =
      scanBoundsProblem(radToDeg(scan.angle_min_rad), radToDeg(scan.increment_rad), scan.size());
  if (!problem.empty()) throw Error("scan: " + problem);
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
