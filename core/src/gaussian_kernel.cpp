#include <algorithm>
#include <cmath>
#include <numbers>

#include "exp_run.h"
#include "kernels.h"

namespace apfm {
namespace {

// Eight interleaved lanes, j = l + 8k: with x_j = x0 + j dx,
//   g_{j+8} = g_j * w_j,  w_j = exp(-8 dx x_j - 32 dx^2),  w_{j+8} = w_j * exp(-64 dx^2),
// two products a beam. Every kBlock beams the lanes re-anchor on exact exps, so rounding stays
// within about 32^2 / 2 products (1e-13 relative).
APFM_HOT_LOOP void addGaussianRun(double amplitude, double x0, double dx, std::span<double> out) {
  constexpr std::size_t kLanes = 8;
  constexpr std::size_t kBlock = 256;
  const std::size_t n = out.size();
  const double x_far = std::max(std::abs(x0), std::abs(x0 + static_cast<double>(n) * dx));
  const double lane_step = kLanes * std::abs(dx);
  if (n < 2 * kLanes || lane_step * x_far + lane_step * lane_step > 600.0 ||
      x_far * x_far > 1400.0) {
    // Short runs, or factors that would over- or underflow: one exp a beam.
    for (std::size_t j = 0; j < n; ++j) {
      const double x = x0 + static_cast<double>(j) * dx;
      out[j] += amplitude * std::exp(-0.5 * x * x);
    }
    return;
  }
  double tail[kLanes];  // exp(-(l dx)^2 / 2)
  double q = std::exp(-0.5 * dx * dx);
  const double c1 = std::exp(-dx * dx);
  tail[0] = 1.0;
  for (std::size_t l = 1; l < kLanes; ++l) {
    tail[l] = tail[l - 1] * q;
    q *= c1;
  }
  double s_pow[kLanes];  // exp(-8 dx^2)^l
  fillPowers(std::exp(-8.0 * dx * dx), s_pow, kLanes);
  const double c = std::exp(-64.0 * dx * dx);
  double* o = out.data();
  for (std::size_t start = 0; start < n; start += kBlock) {
    const double xb = x0 + static_cast<double>(start) * dx;
    double r_pow[kLanes];  // exp(-xb dx)^l
    fillPowers(std::exp(-xb * dx), r_pow, kLanes);
    const double g0 = amplitude * std::exp(-0.5 * xb * xb);
    const double w0 = std::exp(-8.0 * dx * xb - 32.0 * dx * dx);
    double g[kLanes], w[kLanes];
    for (std::size_t l = 0; l < kLanes; ++l) {
      g[l] = g0 * r_pow[l] * tail[l];
      w[l] = w0 * s_pow[l];
    }
    const std::size_t stop = std::min(n, start + kBlock);
    std::size_t j = start;
    for (; j + kLanes <= stop; j += kLanes) {
      for (std::size_t l = 0; l < kLanes; ++l) {
        o[j + l] += g[l];
        g[l] *= w[l];
        w[l] *= c;
      }
    }
    for (std::size_t l = 0; j < stop; ++j, ++l) o[j] += g[l];
  }
}

/// ODG-PF's Gaussian, exp(-x^2 / 2).
class GaussianKernel final : public Kernel {
 public:
  std::string_view name() const override { return "gaussian"; }
  double shape(double x) const override { return std::exp(-0.5 * x * x); }

  void addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const override {
    addGaussianRun(amplitude, x0, dx, out);
  }
};

}  // namespace

const Kernel& gaussianKernel() {
  static const GaussianKernel kernel;
  return kernel;
}

}  // namespace apfm
