#pragma once

#include "apfm/sim/shape.h"

namespace apfm::sim {

/// A vertical cylinder seen from above: a solid circle (world frame, metres). radius_m > 0.
class Cylinder final : public Shape {
 public:
  Cylinder(const Eigen::Vector2d& center_m, double radius_m);

  const Eigen::Vector2d& center() const { return center_; }
  double radiusM() const { return radius_; }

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
};

}  // namespace apfm::sim
