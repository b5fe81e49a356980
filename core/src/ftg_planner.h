#pragma once

#include <vector>

#include "apfm/method_planner.h"

namespace apfm {

/// Follow the Gap (Sezer and Gokasan: "A novel obstacle avoidance algorithm: Follow the Gap
/// Method", Robotics and Autonomous Systems 60, 2012). Every return closer than `threshold`
/// within the field of view (ftg_fov_deg about straight ahead, the paper's 180 degrees) is an
/// obstacle, enlarged by the robot's radius (its borders at +-asin(r / d)); the gaps are the free
/// angles between the obstacles' borders and the view's edges, and the widest one is followed:
/// its centre angle is the paper's
///   phi_gap = arccos((d1 + d2 cos(phi1 + phi2)) / sqrt(d1^2 + d2^2 + 2 d1 d2 cos(phi1 + phi2)))
///             - phi1
/// (phi1, phi2 the borders' angles, d1, d2 their distances; at a view edge the distance is the
/// threshold), and the heading is ((alpha / d_min) phi_gap + phi_goal) / (alpha / d_min + 1) with
/// d_min the nearest obstacle (alpha = ftg_alpha, 100 in the paper). No obstacle: the goal.
class FtgPlanner final : public MethodPlanner {
 public:
  explicit FtgPlanner(const Parameters& params);
  void plan(const PlannerRequest& request, PlannerCommand& out) override;

  /// The paper's gap centre angle for borders at right_rad < left_rad (robot frame) with
  /// distances right_m and left_m.
  static double gapCentreRad(double right_rad, double right_m, double left_rad, double left_m);

 private:
  double threshold_, alpha_, half_fov_, radius_;
  struct Interval {
    double lo, hi, d_lo, d_hi;  ///< angles (rad) and the distances at them
  };
  std::vector<Interval> blocked_;
};

}  // namespace apfm
