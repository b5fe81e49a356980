#pragma once

#include <cstddef>
#include <optional>
#include <string>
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

/// Bounds on a scan the planner accepts. Past them the arithmetic stops being exact enough to
/// index beams (an increment near the smallest double makes 1/increment infinite; an angle near
/// 2^53 radians cannot be stepped by one turn) or the scan is no sensor's (memory).
inline constexpr std::size_t kMaxScanBeams = 10'000'000;
inline constexpr double kMinScanIncrementDeg = 1e-6;   ///< |increment| at least this
inline constexpr double kMaxScanIncrementDeg = 3600.0;  ///< |increment| at most this
inline constexpr double kMaxScanAngleDeg = 1e6;        ///< |angle_min| at most this

/// Why `scan` is outside the bounds above ("angle_increment_deg must be ..."), or empty when
/// it is inside them; the readers put the answer at the right place in their error.
std::string scanBoundsProblem(double angle_min_deg, double increment_deg, std::size_t beams);
/// Throws apfm::Error "scan: <problem>" for a scan outside the bounds; every planner calls it
/// first, so no scan from any source reaches the beam arithmetic out of bounds.
void checkScanBounds(const Scan& scan);

/// The spec's step 1: each reading that is NaN, +-inf, <= 0 or > range_max becomes range_max.
std::vector<double> cleanRanges(const std::vector<double>& ranges_m, double range_max_m);
/// The same, into `out` (resized; its capacity is kept).
void cleanRanges(const std::vector<double>& ranges_m, double range_max_m, std::vector<double>& out);

}  // namespace apfm
