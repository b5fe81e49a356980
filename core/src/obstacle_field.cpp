#include "obstacle_field.h"

#include <cmath>

#include "apfm/angles.h"
#include "apfm/obstacle_detector.h"

namespace apfm {

void setAmplitudes(std::vector<Obstacle>& obstacles, const Kernel& kernel, double range_max_m) {
  for (Obstacle& o : obstacles) o.amplitude = obstacleAmplitude(range_max_m, o.distance_m, kernel);
}

double obstacleFieldAt(const Obstacle& o, const Kernel& kernel, double theta_rad) {
  const double diff = std::abs(wrapAngle(o.center_rad - theta_rad));
  // sigma only reaches 0 when the increment underflows; the beam at the centre then keeps
  // g(0) = 1 and every other beam gets g(inf) = 0.
  const double x = o.sigma_rad > 0.0 ? diff / o.sigma_rad : (diff > 0.0 ? INFINITY : 0.0);
  return o.amplitude * kernel.shape(x);
}

}  // namespace apfm
