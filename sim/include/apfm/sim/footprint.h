#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "apfm/pose2d.h"
#include "apfm/robot_model.h"
#include "apfm/sim/room.h"
#include "apfm/sim/shape.h"

namespace apfm::sim {

/// A robot's footprint with its geometry: a disc centred on the robot, or a convex polygon (the
/// model's corners grown by its padding, each side moved out parallel to itself). Every contact
/// is solved in closed form against each kind of shape (cylinder, box, segment, polyline: its
/// pieces one by one, and the solid region its closed paths bound), for driving straight and for
/// turning in place about the robot's origin: exact up to floating point.
/// Contact means the footprint and the shape share a point (a disc: the shape is closer to the
/// centre than the radius, as before footprints existed).
class Footprint {
 public:
  /// A disc footprint has the diameter `robot_width_m` (plus twice the padding).
  Footprint(const RobotModel& model, double robot_width_m);

  bool isDisc() const { return corners_.empty(); }
  /// The disc's radius (m; only for a disc).
  double discRadiusM() const { return disc_radius_m_; }
  /// The polygon's corners, robot frame (m), counter-clockwise; empty for a disc.
  const std::vector<Eigen::Vector2d>& cornersM() const { return corners_; }
  /// The radius of the smallest circle about the robot's origin that holds the footprint.
  double boundingRadiusM() const { return bounding_radius_m_; }
  /// The corners at `pose_world` (world frame); for a disc, `points` points on its circle.
  std::vector<Eigen::Vector2d> outlineAt(const Pose2D& pose_world, int points = 48) const;

  /// True when the footprint at `pose_world` touches `shape`.
  bool touches(const Shape& shape, const Pose2D& pose_world) const;
  /// How far (m) the footprint at `pose_world` can drive along the unit vector `dir` before it
  /// touches `shape`: 0 when it touches already, nothing when it never does.
  std::optional<double> driveContact(const Shape& shape, const Pose2D& pose_world,
                                     const Eigen::Vector2d& dir) const;
  /// Through how large an angle (rad, in [0, |angle_rad|]) the footprint at `pose_world` can turn
  /// by `angle_rad` (counter-clockwise positive) about the robot's origin before it touches
  /// `shape`: 0 when it touches already, nothing when the whole turn is free. A disc never
  /// touches anything new by turning.
  std::optional<double> turnContact(const Shape& shape, const Pose2D& pose_world,
                                    double angle_rad) const;
  /// The gap between the footprint at `pose_world` and `shape` (m; 0 when they touch, and for a
  /// disc negative when it overlaps, as Robot::clearanceM always was).
  double gapM(const Shape& shape, const Pose2D& pose_world) const;
  /// The gap between the footprint at `pose_world` and the nearest shape of `room` (m; as gapM,
  /// infinity for an empty room): the clearance the recordings and the plotter report.
  double clearanceM(const Room& room, const Pose2D& pose_world) const;
  /// The smallest gap while the footprint drives from `pose_world` to `to_world` (same heading).
  double sweptGapM(const Shape& shape, const Pose2D& pose_world,
                   const Eigen::Vector2d& to_world) const;

 private:
  std::vector<Eigen::Vector2d> cornersAt(const Pose2D& pose_world) const;

  std::vector<Eigen::Vector2d> corners_;
  double disc_radius_m_ = 0.0;
  double bounding_radius_m_ = 0.0;
};

}  // namespace apfm::sim
