#include <algorithm>
#include <cmath>
#include <numbers>

#include "exp_run.h"
#include "kernels.h"

namespace apfm {
namespace {

/// ODG-PF's Gaussian, exp(-x^2 / 2).
class GaussianKernel final : public Kernel {
 public:
  std::string_view name() const override { return "gaussian"; }
  double shape(double x) const override { return std::exp(-0.5 * x * x); }

  // Inside a block starting at xb, with y = j dx:
  //   exp(-(xb + y)^2 / 2) = exp(-xb^2 / 2) * exp(-xb dx)^j * exp(-y^2 / 2),
  // the middle factor geometric in j, the last the same for every block: two exps a block.
  void addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const override {
    constexpr std::size_t kBlock = 32;
    const std::size_t n = out.size();
    if (n == 0) return;
    const std::size_t len = std::min(n, kBlock);
    const double y_span = std::abs(dx) * static_cast<double>(len - 1);
    const double x_far = std::max(std::abs(x0), std::abs(x0 + static_cast<double>(n - 1) * dx));
    if (x_far * y_span > 600.0 || y_span * y_span > 1200.0) {
      Kernel::addShapeRun(amplitude, x0, dx, out);  // the factors would over- or underflow
      return;
    }
    // exp(-(j dx)^2 / 2): neighbours differ by exp(-(2j + 1) dx^2 / 2), itself geometric in j.
    double tail[kBlock];
    const double c = std::exp(-dx * dx);
    double q = std::exp(-0.5 * dx * dx);
    tail[0] = 1.0;
    for (std::size_t j = 1; j < len; ++j) {
      tail[j] = tail[j - 1] * q;
      q *= c;
    }
    double powers[kBlock];
    for (std::size_t start = 0; start < n; start += kBlock) {
      const double xb = x0 + static_cast<double>(start) * dx;
      const double base = amplitude * std::exp(-0.5 * xb * xb);
      const std::size_t m = std::min(kBlock, n - start);
      fillPowers(std::exp(-xb * dx), powers, m);
      double* o = out.data() + start;
      for (std::size_t j = 0; j < m; ++j) o[j] += base * powers[j] * tail[j];
    }
  }
};

}  // namespace

const Kernel& gaussianKernel() {
  static const GaussianKernel kernel;
  return kernel;
}

}  // namespace apfm
