#pragma once

#include <cmath>
#include <mutex>
#include <span>
#include <vector>

#include "apfm/kernel.h"
#include "apfm/planner.h"
#include "hot_loop.h"

namespace apfm {

/// The artificial potential field method of the spec, sections 1-5, with any kernel; the same
/// answers as ReferenceApfmPlanner within the spec's tolerance, about 20-50 times faster:
/// - each obstacle's field is laid down along runs of evenly spaced beams through the kernel's
///   addShapeRun (a recurrence instead of one transcendental a beam and obstacle) and cut where
///   the kernel is negligible;
/// - beam angles and the attractive field are kept per scan geometry;
/// - solveInto reuses the caller's buffers.
class ApfmPlanner final : public Planner {
 public:
  ApfmPlanner(const Parameters& params, const Kernel& kernel);
  Solution solve(const Scan& scan) const override;
  void solveInto(const Scan& scan, Solution& out) const override;

 private:
  /// What depends on the scan's geometry alone (goal and gamma are the planner's): consecutive
  /// scans of one LiDAR share it.
  struct Geometry {
    double angle_min_rad = NAN;
    double increment_rad = NAN;
    std::size_t beams = 0;
    std::vector<double> angles_rad;
    std::vector<double> attractive;
    bool attractive_finite = true;
  };

  /// Copies the scan geometry's angles and attractive field into `out`; true when that field is
  /// finite everywhere.
  bool copyGeometry(const Scan& scan, Solution& out) const;
  /// Adds obstacle `o`'s field to out[j] for the beams first + j * stride, whose angles advance by
  /// `step_rad` modulo a turn (0 < |step_rad| <= pi/8, else the literal formula beam by beam).
  APFM_HOT_LOOP void addObstacleField(const Scan& scan, const Obstacle& o, std::size_t first,
                                      std::size_t stride, double step_rad,
                                      std::span<double> out) const;
  /// The repulsive field of a coarse scan that repeats no angle (200.123 degrees): the beams
  /// split into `stride` (at most 360) interleaved sets whose angles each advance by the fine
  /// `step_rad` (stride x increment modulo a turn), each set laid down by the runs as a fine
  /// scan is and mapped back to beam order, so it costs what a fine scan of as many beams does.
  void addStridedFields(const Scan& scan, const std::vector<Obstacle>& obstacles,
                        std::size_t stride, double step_rad, std::vector<double>& repulsive) const;
  /// The repulsive field of a coarse scan whose beams repeat their angles every `period` beams
  /// (an increment of 200 degrees every 9, of 360 every beam): each obstacle's field at the
  /// period's angles, then copied along the scan, so linear in beams plus obstacles x period.
  void addPeriodicFields(const Scan& scan, const std::vector<Obstacle>& obstacles,
                         std::size_t period, std::vector<double>& repulsive) const;

  Parameters params_;
  const Kernel& kernel_;
  double goal_rad_;
  double negligible_x_;  ///< g(x) < 1e-40 beyond it: farther beams get nothing from an obstacle
  mutable std::mutex geometry_mutex_;  ///< solve() is const and may run on many threads at once
  mutable Geometry geometry_;
};

}  // namespace apfm
