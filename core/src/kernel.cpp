#include "apfm/kernel.h"

namespace apfm {

void Kernel::addShapeRun(double amplitude, double x0, double dx, std::span<double> out) const {
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] += amplitude * shape(x0 + static_cast<double>(j) * dx);
  }
}

void Kernel::addShapeRuns(double amplitude, double step_x, std::span<const ShapeRun> runs) const {
  for (const ShapeRun& run : runs) {
    addShapeRun(amplitude, run.x0, run.approaching ? -step_x : step_x, run.out);
  }
}

}  // namespace apfm
