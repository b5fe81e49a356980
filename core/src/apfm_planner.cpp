#include "apfm_planner.h"

#include <cmath>

#include "apfm/angles.h"
#include "apfm/obstacle_detector.h"

namespace apfm {

ApfmPlanner::ApfmPlanner(const Parameters& params, const Kernel& kernel)
    : params_(params), kernel_(kernel) {}

Solution ApfmPlanner::solve(const Scan& scan) const {
  Solution s;
  const std::size_t n = scan.size();
  const double range_max = params_.range_max;
  const std::vector<double> cleaned = cleanRanges(scan.ranges_m, range_max);
  s.obstacles = detectObstacles(scan, cleaned, params_);
  const double edge = kernel_.edgeValue();
  for (Obstacle& o : s.obstacles) o.amplitude = (range_max - o.distance_m) / edge;

  const double goal_rad = degToRad(params_.goal_deg);
  s.angles_rad.resize(n);
  s.repulsive.assign(n, 0.0);
  s.attractive.resize(n);
  s.total.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = scan.angleRad(i);
    s.angles_rad[i] = theta;
    double rep = 0.0;
    for (const Obstacle& o : s.obstacles) {
      const double diff = std::abs(wrapAngle(o.center_rad - theta));
      // sigma only reaches 0 when the increment underflows; the beam at the centre then keeps
      // g(0) = 1 and every other beam gets g(inf) = 0.
      const double x = o.sigma_rad > 0.0 ? diff / o.sigma_rad : (diff > 0.0 ? INFINITY : 0.0);
      rep += o.amplitude * kernel_.shape(x);
    }
    s.repulsive[i] = rep;
    s.attractive[i] = params_.gamma * std::abs(wrapAngle(goal_rad - theta));
    s.total[i] = s.attractive[i] + s.repulsive[i];
  }
  s.safe_index = selectSafeBeam(s.total, s.angles_rad, goal_rad);
  s.safe_angle_rad = n ? wrapAngle(s.angles_rad[s.safe_index]) : goal_rad;
  return s;
}

}  // namespace apfm
