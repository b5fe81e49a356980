#include "apfm/kernel.h"

namespace apfm {

void Kernel::addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const {
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] += amplitude * shape(x0 + static_cast<double>(j) * dx);
  }
}

}  // namespace apfm
