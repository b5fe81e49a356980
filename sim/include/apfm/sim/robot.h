#pragma once

#include <Eigen/Core>

#include "apfm/pose2d.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// The robot as the loop sees it: a disc of diameter `robot_width` (metres) at a pose in the
/// world frame. It touches a shape when a shape is closer to its centre than its radius.
class Robot {
 public:
  explicit Robot(double diameter_m, const Pose2D& pose_world = Pose2D{});

  double radiusM() const { return radius_; }
  const Pose2D& pose() const { return pose_; }
  Eigen::Vector2d position() const { return {pose_.x_m, pose_.y_m}; }
  void setPose(const Pose2D& pose_world) { pose_ = pose_world; }
  void setYaw(double yaw_rad) { pose_.yaw_rad = yaw_rad; }

  /// The outcome of a drive: how far the robot went and whether it stopped on contact.
  struct Move {
    double driven_m = 0.0;
    bool touched = false;
  };
  /// Drives `distance_m` along the current heading; on contact with any shape it stops where it
  /// touched (the disc just touching, no overlap).
  Move drive(const Room& room, double distance_m);

  /// The gap between the disc and the nearest shape at the current pose (may be negative when
  /// the disc overlaps a shape; infinity in an empty room).
  double clearanceM(const Room& room) const;
  /// The smallest gap between the disc and any shape while its centre runs from `a` to `b`.
  double sweptClearanceM(const Room& room, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) const;

 private:
  double radius_;
  Pose2D pose_;
};

}  // namespace apfm::sim
