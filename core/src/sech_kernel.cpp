#include <cmath>
#include <numbers>

#include "exp_run.h"
#include "kernels.h"

namespace apfm {
namespace {

/// The hyperbolic secant distribution's shape, sech(pi x / 2). cosh overflows to inf for large x,
/// which gives the right limit 0.
class SechKernel final : public Kernel {
 public:
  std::string_view name() const override { return "sech"; }
  double shape(double x) const override { return 1.0 / std::cosh(std::numbers::pi * x / 2.0); }
  // sech(y) = 2p / (1 + p^2) with p = exp(-y): one division a beam instead of a cosh.
  void addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const override {
    addExpRun(amplitude, std::numbers::pi / 2.0, x0, dx, out,
              [](double p) { return 2.0 * p / (1.0 + p * p); });
  }
};

}  // namespace

const Kernel& sechKernel() {
  static const SechKernel kernel;
  return kernel;
}

}  // namespace apfm
