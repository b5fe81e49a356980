#include <cmath>
#include <numbers>

#include "kernels.h"

namespace apfm {
namespace {

/// The paper's eq. (4): the Laplace distribution's shape, exp(-sqrt(2) x).
class LaplaceKernel final : public Kernel {
 public:
  std::string_view name() const override { return "laplace"; }
  double shape(double x) const override { return std::exp(-std::numbers::sqrt2 * x); }
};

}  // namespace

const Kernel& laplaceKernel() {
  static const LaplaceKernel kernel;
  return kernel;
}

}  // namespace apfm
