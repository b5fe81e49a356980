#include <cmath>
#include <numbers>

#include "kernels.h"

namespace apfm {
namespace {

/// The hyperbolic secant distribution's shape, sech(pi x / 2). cosh overflows to inf for large x,
/// which gives the right limit 0.
class SechKernel final : public Kernel {
 public:
  std::string_view name() const override { return "sech"; }
  double shape(double x) const override { return 1.0 / std::cosh(std::numbers::pi * x / 2.0); }
};

}  // namespace

const Kernel& sechKernel() {
  static const SechKernel kernel;
  return kernel;
}

}  // namespace apfm
