#pragma once

#include <optional>

#include <Eigen/Core>

namespace apfm::sim {

/// An obstacle's footprint in the world frame (metres). The LiDAR and the collision check see
/// shapes only through this interface, so new kinds (polygons, moving obstacles) leave them as
/// they are.
class Shape {
 public:
  virtual ~Shape() = default;
  /// Distance along the unit ray `origin + t * dir` to the first point of the boundary with
  /// t > 0, or nothing when the ray misses.
  virtual std::optional<double> rayDistance(const Eigen::Vector2d& origin,
                                            const Eigen::Vector2d& dir) const = 0;
  /// Distance from `point` to the shape (0 inside).
  virtual double distanceTo(const Eigen::Vector2d& point) const = 0;
};

}  // namespace apfm::sim
