#pragma once

#include <vector>

#include "apfm/sim/shape.h"

namespace apfm::sim {

/// Chains of straight pieces (world frame, metres): the cut of a Gazebo mesh by the LiDAR's
/// plane, or any outline written as points. A closed path joins its last point to its first;
/// the closed paths together bound a solid region by the even-odd rule (a wall's outer and inner
/// loop bound the wall, not the room it surrounds); open paths are walls of no thickness. As
/// exact as the other shapes: every query is the exact answer over its pieces, which are culled
/// by each path's bounding box first.
class Polyline final : public Shape {
 public:
  struct Path {
    std::vector<Eigen::Vector2d> points_m;  ///< two or more (three or more when closed)
    bool closed = false;
  };

  /// Paths with too few points must not be passed (the room file reader says so first).
  explicit Polyline(std::vector<Path> paths);

  const std::vector<Path>& paths() const { return paths_; }
  /// Number of straight pieces over all paths.
  std::size_t pieceCount() const { return pieces_.size(); }

  ShapeKind kind() const override { return ShapeKind::kPolyline; }
  std::optional<double> rayDistance(const Eigen::Vector2d& origin,
                                    const Eigen::Vector2d& dir) const override;
  double distanceTo(const Eigen::Vector2d& point) const override;
  double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const override;
  std::optional<double> discContact(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                    double radius_m) const override;
  BoundingCircle boundingCircle() const override { return bounding_; }
  nlohmann::json toJson() const override;
  /// The points of every path one after the other (draw paths() to keep them apart).
  std::vector<Eigen::Vector2d> outline(int circle_points = 64) const override;

  /// True when `point` is strictly inside the region the closed paths bound.
  bool inside(const Eigen::Vector2d& point) const;

 private:
  struct Piece {
    Eigen::Vector2d a, b;
  };
  struct Bounds {
    Eigen::Vector2d lo, hi;
    std::size_t first, last;  ///< pieces_[first, last)
  };
  /// Smallest distance from `point` to any piece, skipping paths farther than `best`.
  double boundaryDistance(const Eigen::Vector2d& point) const;

  std::vector<Path> paths_;
  std::vector<Piece> pieces_;
  std::vector<bool> closed_piece_;
  std::vector<Bounds> bounds_;
  BoundingCircle bounding_;
};

}  // namespace apfm::sim
