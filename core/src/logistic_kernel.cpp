#include <cmath>
#include <numbers>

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
};

}  // namespace

const Kernel& logisticKernel() {
  static const LogisticKernel kernel;
  return kernel;
}

}  // namespace apfm
