// The planner on any scan and parameters: the bytes give the parameters, the scan's geometry and
// its ranges. Every input must end in a solution whose numbers are all finite, or in an
// apfm::Error naming the parameter or the scan bound; a crash, a hang, another exception or a
// non-finite number in the answer is a finding.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "apfm/error.h"
#include "apfm/planner.h"

namespace {

void requireFinite(double v, const char* what) {
  if (!std::isfinite(v)) {
    std::fprintf(stderr, "fuzz_planner: non-finite %s: %g\n", what, v);
    std::abort();
  }
}

/// Mostly ordinary values, sometimes any double at all: the extremes that once crashed or hung
/// the planner are a byte away.
double anyDouble(FuzzedDataProvider& in, double lo, double hi) {
  if (in.ConsumeBool()) return in.ConsumeFloatingPoint<double>();
  return in.ConsumeFloatingPointInRange(lo, hi);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  apfm::Parameters params;
  params.threshold = anyDouble(in, 0.01, 5.0);
  params.robot_width = anyDouble(in, 0.0, 1.0);
  params.range_max = anyDouble(in, 0.1, 30.0);
  params.gamma = anyDouble(in, 0.0, 20.0);
  params.goal_deg = anyDouble(in, -360.0, 360.0);
  static const char* const kKernels[] = {"laplace", "gaussian", "sech", "logistic"};
  params.kernel = kKernels[in.ConsumeIntegralInRange<int>(0, 3)];
  params.method = in.ConsumeBool() ? "apfm" : "apf";
  params.k_att = anyDouble(in, 0.0, 5.0);
  params.k_rep = anyDouble(in, 0.0, 5.0);
  apfm::Scan scan;
  scan.angle_min_rad = anyDouble(in, -7.0, 7.0);
  scan.increment_rad = anyDouble(in, -0.2, 0.2);
  const std::size_t beams = in.ConsumeIntegralInRange<std::size_t>(0, 4096);
  scan.ranges_m.reserve(beams);
  for (std::size_t i = 0; i < beams && in.remaining_bytes() > 0; ++i) {
    scan.ranges_m.push_back(anyDouble(in, 0.0, 10.0));
  }
  try {
    const auto planner = apfm::makePlanner(params);
    const apfm::Solution s = planner->solve(scan);
    if (scan.size() == 0) return 0;
    requireFinite(s.safe_angle_rad, "safe angle");
    for (const double v : s.repulsive) requireFinite(v, "repulsive magnitude");
    for (const double v : s.attractive) requireFinite(v, "attractive magnitude");
    for (const double v : s.total) requireFinite(v, "total magnitude");
    for (const apfm::Obstacle& o : s.obstacles) requireFinite(o.amplitude, "obstacle amplitude");
  } catch (const apfm::Error&) {
  }
  return 0;
}
