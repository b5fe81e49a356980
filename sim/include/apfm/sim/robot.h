#pragma once

#include <Eigen/Core>

#include "apfm/pose2d.h"
#include "apfm/sim/footprint.h"
#include "apfm/sim/room.h"

namespace apfm::sim {

/// The robot as the loop sees it: its Footprint at a pose in the world frame (a disc of diameter
/// `robot_width` for the paper's robot, a polygon such as the Jackal's rectangle). Moving
/// obstacles are met by a disc footprint only (the Navigator refuses a polygon among them).
class Robot {
 public:
  /// A disc of diameter `diameter_m`.
  explicit Robot(double diameter_m, const Pose2D& pose_world = Pose2D{});
  explicit Robot(Footprint footprint, const Pose2D& pose_world = Pose2D{});

  const Footprint& footprint() const { return footprint_; }
  /// The disc's radius; for a polygon, the radius of the circle about the origin that holds it.
  double radiusM() const { return footprint_.boundingRadiusM(); }
  const Pose2D& pose() const { return pose_; }
  Eigen::Vector2d position() const { return {pose_.x_m, pose_.y_m}; }
  void setPose(const Pose2D& pose_world) { pose_ = pose_world; }
  void setYaw(double yaw_rad) { pose_.yaw_rad = yaw_rad; }

  /// The outcome of a drive: how far the robot went and whether it stopped on contact.
  struct Move {
    double driven_m = 0.0;
    bool touched = false;
    /// Seconds from the start of a timed drive until the robot stopped (0 for an untimed one).
    double elapsed_s = 0.0;
  };
  /// Drives `distance_m` along the current heading in `room` as it stands (its moving obstacles
  /// frozen); on contact with any shape it stops where it touched (the disc just touching, no
  /// overlap).
  Move drive(const Room& room, double distance_m);
  /// Drives `distance_m` along the current heading at constant speed during the `duration_s`
  /// seconds from `start_time_s`, while the moving obstacles of `room` (the world at time 0, see
  /// Room::at) move too; on contact with any shape, standing or moving (also one that runs into
  /// the robot), it stops where it touched. The contact with a moving cylinder is solved exactly.
  /// In a room where nothing moves this is drive(room, distance_m).
  Move drive(const Room& room, double distance_m, double start_time_s, double duration_s);

  /// The outcome of a turn in place: the angle turned (rad, signed as asked) and whether the
  /// footprint stopped on contact.
  struct Turn {
    double turned_rad = 0.0;
    bool touched = false;
  };
  /// Turns by `angle_rad` (counter-clockwise positive) about the robot's origin among the
  /// standing shapes of `room`; on contact it stops at the angle where it touched.
  Turn turn(const Room& room, double angle_rad);

  /// The gap between the footprint and the nearest shape at the current pose (may be negative when
  /// the disc overlaps a shape; infinity in an empty room).
  double clearanceM(const Room& room) const;
  /// The smallest gap between the footprint (at the current heading) and any shape while its
  /// centre runs from `a` to `b`.
  double sweptClearanceM(const Room& room, const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b) const;
  /// The same while the centre runs from `a` at `start_time_s` to `b` `duration_s` later at
  /// constant speed, and the moving obstacles of `room` (the world at time 0) move.
  double sweptClearanceM(const Room& room, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         double start_time_s, double duration_s) const;

 private:
  Footprint footprint_;
  Pose2D pose_;
};

}  // namespace apfm::sim
