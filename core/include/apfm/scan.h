#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace apfm {

/// One LiDAR sweep in the robot frame (REP 103: x forward, y left, angles counter-clockwise).
///
/// Beam i points at `angle_min_rad + i * increment_rad`. The increment may be negative but never
/// zero. A range that is NaN means "no return" (a file's `null`); other odd readings (<= 0,
/// +-inf, beyond the range) are kept as read and cleaned by `cleanRanges`.
struct Scan {
  double angle_min_rad = 0.0;
  double increment_rad = 0.0;
  std::vector<double> ranges_m;
  /// The sensor's own range, when the source gives one (metres).
  std::optional<double> range_max_m;

  std::size_t size() const { return ranges_m.size(); }
  /// Angle of beam i in radians, not wrapped.
  double angleRad(std::size_t i) const {
    return angle_min_rad + static_cast<double>(i) * increment_rad;
  }
  /// True when the beams cover the whole circle: N * |increment| >= 360 deg - 0.001 deg.
  bool coversFullCircle() const;
};

/// The spec's step 1: each reading that is NaN, +-inf, <= 0 or > range_max becomes range_max.
std::vector<double> cleanRanges(const std::vector<double>& ranges_m, double range_max_m);
/// The same, into `out` (resized; its capacity is kept).
void cleanRanges(const std::vector<double>& ranges_m, double range_max_m, std::vector<double>& out);

}  // namespace apfm
