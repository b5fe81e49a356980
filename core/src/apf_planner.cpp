#include "apf_planner.h"

#include <cmath>

#include "apfm/angles.h"
#include "apfm/obstacle_detector.h"

namespace apfm {

ApfPlanner::ApfPlanner(const Parameters& params) : params_(params) {}

Solution ApfPlanner::solve(const Scan& scan) const {
  checkScanBounds(scan);
  Solution s;
  const std::size_t n = scan.size();
  const double range_max = params_.range_max;
  const std::vector<double> cleaned = cleanRanges(scan.ranges_m, range_max);
  // Obstacles are shown for reference; the classic field has no per-obstacle amplitude.
  s.obstacles = detectObstacles(scan, cleaned, params_);

  const double goal_rad = degToRad(params_.goal_deg);
  const double att_x = params_.k_att * std::cos(goal_rad);
  const double att_y = params_.k_att * std::sin(goal_rad);
  double rep_x = 0.0, rep_y = 0.0;
  s.angles_rad.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = scan.angleRad(i);
    s.angles_rad[i] = theta;
    const double r = cleaned[i];
    if (r < range_max) {
      const double w = params_.k_rep * (1.0 / r - 1.0 / range_max);
      rep_x -= w * std::cos(theta);
      rep_y -= w * std::sin(theta);
    }
  }
  s.attractive.resize(n);
  s.repulsive.resize(n);
  s.total.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double ux = std::cos(s.angles_rad[i]);
    const double uy = std::sin(s.angles_rad[i]);
    s.attractive[i] = -(att_x * ux + att_y * uy);
    s.repulsive[i] = -(rep_x * ux + rep_y * uy);
    s.total[i] = s.attractive[i] + s.repulsive[i];
  }
  s.safe_index = selectSafeBeam(s.total, s.angles_rad, goal_rad);
  s.safe_angle_rad = n ? wrapAngle(s.angles_rad[s.safe_index]) : goal_rad;
  return s;
}

}  // namespace apfm
