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
  void addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const override {
    addExpRun(amplitude, kRate, x0, dx, out, SechOfP{});
  }
  void addShapeRuns(double amplitude, double step_x,
                    std::span<const ShapeRun> runs) const override {
    addExpRuns(amplitude, kRate, step_x, runs, SechOfP{});
  }

 private:
  static constexpr double kRate = std::numbers::pi / 2.0;
  // sech(y) = 2p / (1 + p^2) with p = exp(-y): one division a beam instead of a cosh.
  struct SechOfP {
    double operator()(double p) const { return 2.0 * p / (1.0 + p * p); }
  };
};

}  // namespace

const Kernel& sechKernel() {
  static const SechKernel kernel;
  return kernel;
}

}  // namespace apfm
