#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>

#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/scan.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// A simulated 2D LiDAR: `lidar_beams` beams from `lidar_angle_min_deg` in steps of
/// `lidar_increment_deg` (robot frame), range `range_max`, exact ray casting against every shape
/// of a room. Optional noise: Gaussian range noise of `lidar_noise_sigma` m and a chance
/// `lidar_dropout` that a beam returns nothing, drawn from a generator seeded with `seed`, so the
/// same parameters give the same sequence of scans on every machine.
class Lidar {
 public:
  explicit Lidar(const Parameters& params);

  /// One sweep from `pose_world`. A beam with no shape within range is NaN (no return); the
  /// scan's range_max_m is `range_max`. Advances the noise generator when noise is on.
  Scan scan(const Room& room, const Pose2D& pose_world);

  /// The distance along the unit ray to the nearest shape of the room, or nothing.
  static std::optional<double> castRay(const Room& room, const Eigen::Vector2d& origin,
                                       const Eigen::Vector2d& dir);

 private:
  double uniform();
  double standardNormal();

  double angle_min_rad_;
  double increment_rad_;
  int beams_;
  double range_max_m_;
  double noise_sigma_m_;
  double dropout_;
  std::mt19937_64 rng_;
  std::optional<double> spare_normal_;
};

}  // namespace apfm::sim
