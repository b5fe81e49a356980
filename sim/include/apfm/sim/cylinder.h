#pragma once

#include "apfm/sim/shape.h"

namespace apfm::sim {

/// A vertical cylinder seen from above: a solid circle (world frame, metres). radius_m > 0.
///
/// A cylinder may move: `velocity_mps` (world frame, m/s) is its velocity at the instant the
/// room it belongs to describes. The shape itself stays where it is (every geometric query below
/// sees it at `center()`); the room moves it (Room::at), bouncing it off the room's walls.
class Cylinder final : public Shape {
 public:
  Cylinder(const Eigen::Vector2d& center_m, double radius_m,
           const Eigen::Vector2d& velocity_mps = Eigen::Vector2d::Zero());

  const Eigen::Vector2d& center() const { return center_; }
  double radiusM() const { return radius_; }
  const Eigen::Vector2d& velocityMps() const { return velocity_; }
  bool moves() const { return velocity_.x() != 0.0 || velocity_.y() != 0.0; }

  ShapeKind kind() const override { return ShapeKind::kCylinder; }
  std::optional<double> rayDistance(const Eigen::Vector2d& origin,
                                    const Eigen::Vector2d& dir) const override;
  double distanceTo(const Eigen::Vector2d& point) const override;
  double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const override;
  std::optional<double> discContact(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                    double radius_m) const override;
  BoundingCircle boundingCircle() const override { return {center_, radius_}; }
  nlohmann::json toJson() const override;
  std::vector<Eigen::Vector2d> outline(int circle_points = 64) const override;

 private:
  Eigen::Vector2d center_;
  double radius_;
  Eigen::Vector2d velocity_;
};

}  // namespace apfm::sim
