#pragma once

#include <span>
#include <vector>

#include "apfm/kernel.h"
#include "apfm/obstacle.h"
#include "apfm/parameters.h"
#include "apfm/scan.h"

namespace apfm {

/// Spec sections 2 and 3 on cleaned ranges (see cleanRanges): the maximal runs of beams with
/// r < threshold, joined across the end of a full-circle scan, with width, centre, mean distance
/// and the enlarged half-angle sigma. Amplitudes are left 0: they depend on the kernel.
std::vector<Obstacle> detectObstacles(const Scan& scan, const std::vector<double>& cleaned_m,
                                      const Parameters& params);
/// The same, into `out` (cleared first; its capacity is kept). `tan_half_width`, when given, is
/// a memo of tan(count * |increment| / 2) by count for this scan's increment (NaN where not yet
/// known), kept by a caller that detects scan after scan of one LiDAR; results are the same.
void detectObstacles(const Scan& scan, const std::vector<double>& cleaned_m,
                     const Parameters& params, std::vector<Obstacle>& out,
                     std::vector<double>* tan_half_width = nullptr);

/// Spec section 4: the amplitude A_k = (range_max_m - distance_m) / g(1) of an obstacle at mean
/// distance `distance_m`, so that its field at the edge of its sigma equals its closeness. The
/// one place the formula lives: the planners and the plotter's detected obstacles both call it.
double obstacleAmplitude(double range_max_m, double distance_m, const Kernel& kernel);

/// Spec section 5: the beam with the smallest total; totals within 1e-9 * max(1, |min|) tie, and
/// among ties the beam closest to `goal_rad` (within 1e-9 rad counts equal), then the lowest index.
std::size_t selectSafeBeam(const std::vector<double>& total, const std::vector<double>& angles_rad,
                           double goal_rad);
/// The same, for a caller that already knows `min_total`, the smallest element of `total`, and
/// optionally the smallest of each chunk of `chunk` consecutive totals (`chunk_min[k]` for
/// total[k * chunk, (k + 1) * chunk)): chunks above the tie limit are then skipped unread.
std::size_t selectSafeBeam(const std::vector<double>& total, const std::vector<double>& angles_rad,
                           double goal_rad, double min_total,
                           std::span<const double> chunk_min = {}, std::size_t chunk = 0);

}  // namespace apfm
