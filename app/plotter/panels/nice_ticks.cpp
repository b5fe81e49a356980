#include "panels/nice_ticks.h"

#include <cmath>
#include <initializer_list>

namespace apfm::plotter {

double niceTickInterval(double span, double count) {
  if (!(span > 0.0) || !(count > 0.0) || !std::isfinite(span)) return 1.0;
  const double rough = span / count;
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  double interval = power;
  for (double step : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    interval = step * power;
    if (interval >= rough) break;
  }
  return interval;
}

}  // namespace apfm::plotter
