#include "reference_apfm_planner.h"

#include <cmath>

#include "apfm/angles.h"
#include "apfm/obstacle_detector.h"
#include "obstacle_field.h"

namespace apfm {

ReferenceApfmPlanner::ReferenceApfmPlanner(const Parameters& params, const Kernel& kernel)
    : params_(params), kernel_(kernel) {}

Solution ReferenceApfmPlanner::solve(const Scan& scan) const {
  checkScanBounds(scan);
  Solution s;
  const std::size_t n = scan.size();
  const double range_max = params_.range_max;
  const std::vector<double> cleaned = cleanRanges(scan.ranges_m, range_max);
  s.obstacles = detectObstacles(scan, cleaned, params_);
  setAmplitudes(s.obstacles, kernel_, range_max);

  const double goal_rad = degToRad(params_.goal_deg);
  s.angles_rad.resize(n);
  s.repulsive.assign(n, 0.0);
  s.attractive.resize(n);
  s.total.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = scan.angleRad(i);
    s.angles_rad[i] = theta;
    double rep = 0.0;
    for (const Obstacle& o : s.obstacles) rep += obstacleFieldAt(o, kernel_, theta);
    s.repulsive[i] = rep;
    s.attractive[i] = params_.gamma * std::abs(wrapAngle(goal_rad - theta));
    s.total[i] = s.attractive[i] + s.repulsive[i];
  }
  s.safe_index = selectSafeBeam(s.total, s.angles_rad, goal_rad);
  s.safe_angle_rad = n ? wrapAngle(s.angles_rad[s.safe_index]) : goal_rad;
  return s;
}

}  // namespace apfm
