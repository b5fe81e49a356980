#pragma once

#include "apfm/sim/shape.h"

namespace apfm::sim {

/// A wall of no thickness from `a_m` to `b_m` (world frame, metres): the room's outer walls are
/// four of them.
class Segment final : public Shape {
 public:
  Segment(const Eigen::Vector2d& a_m, const Eigen::Vector2d& b_m);

  const Eigen::Vector2d& a() const { return a_; }
  const Eigen::Vector2d& b() const { return b_; }

  ShapeKind kind() const override { return ShapeKind::kSegment; }
  std::optional<double> rayDistance(const Eigen::Vector2d& origin,
                                    const Eigen::Vector2d& dir) const override;
  double distanceTo(const Eigen::Vector2d& point) const override;
  double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const override;
  std::optional<double> discContact(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                    double radius_m) const override;
  BoundingCircle boundingCircle() const override;
  nlohmann::json toJson() const override;
  std::vector<Eigen::Vector2d> outline(int circle_points = 64) const override;

 private:
  Eigen::Vector2d a_;
  Eigen::Vector2d b_;
};

}  // namespace apfm::sim
