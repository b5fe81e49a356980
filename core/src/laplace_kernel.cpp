#include <cmath>
#include <numbers>

#include "exp_run.h"
#include "kernels.h"

namespace apfm {
namespace {

/// The paper's eq. (4): the Laplace distribution's shape, exp(-sqrt(2) x).
class LaplaceKernel final : public Kernel {
 public:
  std::string_view name() const override { return "laplace"; }
  double shape(double x) const override { return std::exp(-std::numbers::sqrt2 * x); }
  void addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const override {
    addExpRun(amplitude, std::numbers::sqrt2, x0, dx, out, LinearInP{});
  }
  void addShapeRuns(double amplitude, double step_x,
                    std::span<const ShapeRun> runs) const override {
    addExpRuns(amplitude, std::numbers::sqrt2, step_x, runs, LinearInP{});
  }
};

}  // namespace

const Kernel& laplaceKernel() {
  static const LaplaceKernel kernel;
  return kernel;
}

}  // namespace apfm
