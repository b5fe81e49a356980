#include "obstacle_field.h"

#include <cmath>

#include "apfm/angles.h"

namespace apfm {

void setAmplitudes(std::vector<Obstacle>& obstacles, const Kernel& kernel, double range_max_m) {
  const double edge = kernel.edgeValue();
  for (Obstacle& o : obstacles) o.amplitude = (range_max_m - o.distance_m) / edge;
}

double obstacleFieldAt(const Obstacle& o, const Kernel& kernel, double theta_rad) {
  const double diff = std::abs(wrapAngle(o.center_rad - theta_rad));
  // sigma only reaches 0 when the increment underflows; the beam at the centre then keeps
  // g(0) = 1 and every other beam gets g(inf) = 0.
  const double x = o.sigma_rad > 0.0 ? diff / o.sigma_rad : (diff > 0.0 ? INFINITY : 0.0);
  return o.amplitude * kernel.shape(x);
}

}  // namespace apfm
