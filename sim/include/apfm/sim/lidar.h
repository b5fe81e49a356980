#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>

#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/scan.h"
#include "apfm/sim/beam_broad_phase.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// A simulated 2D LiDAR: `lidar_beams` beams from `lidar_angle_min_deg` in steps of
/// `lidar_increment_deg` (robot frame), range `range_max` (returns closer than the robot
/// model's `lidar_range_min_m` are no returns), exact ray casting against the shapes
/// of a room; a broad phase (BeamBroadPhase) picks for each beam the shapes it may hit, with the
/// very same ranges as testing every shape. Optional noise: Gaussian range noise of
/// `lidar_noise_sigma` m and a chance `lidar_dropout` that a beam returns nothing, drawn from a
/// generator seeded with `seed`, so the same parameters give the same sequence of scans on every
/// machine.
class Lidar {
 public:
  explicit Lidar(const Parameters& params);

  /// One sweep from `pose_world`. A beam with no shape within range is NaN (no return); the
  /// scan's range_max_m is `range_max`. Advances the noise generator when noise is on.
  Scan scan(const Room& room, const Pose2D& pose_world);
  /// The same sweep testing every beam against every shape: the reference the broad phase is
  /// measured and tested against (bit for bit the same scan).
  Scan scanEveryShape(const Room& room, const Pose2D& pose_world);

  /// The distance along the unit ray to the nearest shape of the room, or nothing.
  static std::optional<double> castRay(const Room& room, const Eigen::Vector2d& origin,
                                       const Eigen::Vector2d& dir);

 private:
  /// A sweep whose beam i, pointing along `dir` from `origin`, reads nearest(i, origin, dir).
  template <typename Nearest>
  Scan sweep(const Pose2D& pose_world, Nearest nearest);
  double uniform();
  double standardNormal();

  double angle_min_rad_;
  double increment_rad_;
  int beams_;
  double range_max_m_;
  double range_min_m_;  ///< the robot model's sensor: a closer return is no return
  double noise_sigma_m_;
  double dropout_;
  std::mt19937_64 rng_;
  std::optional<double> spare_normal_;
  BeamBroadPhase broad_phase_;
};

}  // namespace apfm::sim
