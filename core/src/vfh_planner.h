#pragma once

#include <vector>

#include "apfm/method_planner.h"

namespace apfm {

/// VFH+ (Ulrich and Borenstein: "VFH+: Reliable Obstacle Avoidance for Fast Mobile Robots",
/// ICRA 1998), from one scan: the scan's returns fill the active window (vfh_window_cells cells
/// of vfh_cell_size a side, Player's vfh defaults 61 x 0.1 m) with certainty 1; each occupied
/// cell adds m = c^2 (a - b d^2) (a = 2, b = 1 / d_max^2, so that a - b d_max^2 = 1 as the paper
/// asks) to every sector (vfh_sector_deg wide) within its enlargement angle
/// asin((r_robot + vfh_safety) / d); the binary histogram thresholds that with hysteresis
/// (vfh_threshold_high blocks, below vfh_threshold_low frees, between keeps the last step's);
/// the robot turns on the spot, so the masked histogram is the binary one; sectors the scan does
/// not see are blocked. Valleys wider than vfh_wide_sectors give their two borders moved in by
/// s_max / 2 and the goal if inside, narrower ones their centre; the candidate of least
/// mu1 |c - goal| + mu2 |c - heading| + mu3 |c - previous| is the heading.
class VfhPlanner final : public MethodPlanner {
 public:
  explicit VfhPlanner(const Parameters& params);
  void plan(const PlannerRequest& request, PlannerCommand& out) override;

  /// The last step's primary and binary histograms, sector k centred on k * sector (robot
  /// frame, k = 0 .. n-1 going counter-clockwise from straight ahead).
  const std::vector<double>& primary() const { return primary_; }
  const std::vector<char>& blocked() const { return blocked_; }
  double sectorRad() const { return sector_; }

 private:
  double cell_, sector_, safety_, low_, high_, mu1_, mu2_, mu3_;
  int window_, wide_;
  double radius_;
  std::vector<double> primary_;
  std::vector<char> blocked_;
  std::vector<char> occupied_;
  bool has_previous_ = false;
  double previous_world_rad_ = 0.0;
};

}  // namespace apfm
