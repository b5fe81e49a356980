#pragma once

#include "apfm/sim/shape.h"

namespace apfm::sim {

/// A solid rectangle (world frame, metres): `width_m` along its own x axis and `height_m` along
/// its own y axis, turned by `yaw_rad` counter-clockwise about its centre. Sizes > 0.
class Box final : public Shape {
 public:
  Box(const Eigen::Vector2d& center_m, double width_m, double height_m, double yaw_rad);
  /// The same box from a yaw in degrees, kept as given so that a room file writes back the
  /// number it read (30, not 29.999999999999996).
  static Box fromYawDeg(const Eigen::Vector2d& center_m, double width_m, double height_m,
                        double yaw_deg);

  const Eigen::Vector2d& center() const { return center_; }
  double widthM() const { return half_.x() * 2.0; }
  double heightM() const { return half_.y() * 2.0; }
  double yawRad() const { return yaw_; }
  /// The yaw as given (degrees), so that an edited box writes back the number it was built with.
  double yawDeg() const { return yaw_deg_; }
  /// The four corners, counter-clockwise, world frame.
  std::vector<Eigen::Vector2d> corners() const;

  ShapeKind kind() const override { return ShapeKind::kBox; }
  std::optional<double> rayDistance(const Eigen::Vector2d& origin,
                                    const Eigen::Vector2d& dir) const override;
  double distanceTo(const Eigen::Vector2d& point) const override;
  double distanceToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const override;
  std::optional<double> discContact(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                                    double radius_m) const override;
  BoundingCircle boundingCircle() const override { return {center_, half_.norm()}; }
  nlohmann::json toJson() const override;
  std::vector<Eigen::Vector2d> outline(int circle_points = 64) const override;

 private:
  /// World point or direction into the box's own frame (centre at the origin, axes aligned).
  Eigen::Vector2d toLocal(const Eigen::Vector2d& point) const;
  Eigen::Vector2d toLocalDir(const Eigen::Vector2d& dir) const;

  Eigen::Vector2d center_;
  Eigen::Vector2d half_;
  double yaw_;
  double yaw_deg_;
  double cos_;
  double sin_;
};

}  // namespace apfm::sim
