#include <cmath>
#include <numbers>

#include "exp_run.h"
#include "kernels.h"

namespace apfm {
namespace {

/// The logistic distribution's shape, sech^2(pi x / (2 sqrt 3)), unit variance.
class LogisticKernel final : public Kernel {
 public:
  std::string_view name() const override { return "logistic"; }
  double shape(double x) const override {
    const double s = 1.0 / std::cosh(std::numbers::pi * x / (2.0 * std::numbers::sqrt3));
    return s * s;
  }
  void addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const override {
    addExpRun(amplitude, kRate, x0, dx, out, SechSquaredOfP{});
  }
  void addShapeRuns(double amplitude, double step_x,
                    std::span<const ShapeRun> runs) const override {
    addExpRuns(amplitude, kRate, step_x, runs, SechSquaredOfP{});
  }

 private:
  static constexpr double kRate = std::numbers::pi / (2.0 * std::numbers::sqrt3);
  // sech^2(y) = (2p / (1 + p^2))^2 with p = exp(-y).
  struct SechSquaredOfP {
    double operator()(double p) const {
      const double s = 2.0 * p / (1.0 + p * p);
      return s * s;
    }
  };
};

}  // namespace

const Kernel& logisticKernel() {
  static const LogisticKernel kernel;
  return kernel;
}

}  // namespace apfm
