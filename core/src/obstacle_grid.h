#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace apfm {

/// A scan's obstacle points (robot frame, m) bucketed in a uniform grid, so that "the points
/// within r of q" visits only the cells near q: DWA asks it for the clearance at every point of
/// every rolled-out arc. Rebuilt each step, reusing its buffers.
class ObstacleGrid {
 public:
  /// Buckets `points` in cells of `cell_m`; points farther than `reach_m` from the origin are
  /// dropped (no arc reaches them).
  void build(const std::vector<Eigen::Vector2d>& points, double cell_m, double reach_m);
  /// The distance from q to the nearest point, or `cap_m` when none is nearer than `cap_m`
  /// (cap_m <= the cell size: the 3 x 3 cells around q hold every point that near).
  double nearestM(const Eigen::Vector2d& q, double cap_m) const;
  /// Calls f(point) for each point within the 3 x 3 cells around q (a superset of those within
  /// one cell of q); f returns false to stop. Returns false when f stopped.
  template <typename F>
  bool forEachNear(const Eigen::Vector2d& q, F&& f) const {
    const long cx = cellOf(q.x() - origin_.x()), cy = cellOf(q.y() - origin_.y());
    for (long y = cy - 1; y <= cy + 1; ++y) {
      if (y < 0 || y >= size_) continue;
      for (long x = cx - 1; x <= cx + 1; ++x) {
        if (x < 0 || x >= size_) continue;
        const std::size_t c = static_cast<std::size_t>(y * size_ + x);
        for (std::uint32_t i = start_[c]; i < start_[c + 1]; ++i) {
          if (!f(sorted_[i])) return false;
        }
      }
    }
    return true;
  }
  bool empty() const { return sorted_.empty(); }

 private:
  long cellOf(double v) const { return static_cast<long>(std::floor(v / cell_m_)); }

  double cell_m_ = 1.0;
  long size_ = 0;  ///< cells a side
  Eigen::Vector2d origin_{0.0, 0.0};
  std::vector<std::uint32_t> start_;  ///< size_^2 + 1 offsets into sorted_
  std::vector<Eigen::Vector2d> sorted_;
  std::vector<std::uint32_t> cell_of_;  ///< per kept point
  std::vector<Eigen::Vector2d> kept_;
};

}  // namespace apfm
