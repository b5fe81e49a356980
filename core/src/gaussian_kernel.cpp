#include <cmath>
#include <numbers>

#include "kernels.h"

namespace apfm {
namespace {

/// ODG-PF's Gaussian, exp(-x^2 / 2).
class GaussianKernel final : public Kernel {
 public:
  std::string_view name() const override { return "gaussian"; }
  double shape(double x) const override { return std::exp(-0.5 * x * x); }
};

}  // namespace

const Kernel& gaussianKernel() {
  static const GaussianKernel kernel;
  return kernel;
}

}  // namespace apfm
