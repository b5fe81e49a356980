#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace apfm {

/// What the loop and the LiDAR need to know of a robot: its footprint, where its LiDAR sits on
/// it, the sensor itself, the width the APFM enlarges obstacles by, and its limits. Plain values;
/// the geometry of the footprint (collisions while driving and turning) is sim::Footprint's.
/// Named models: robotModelByName. Robot frame: x forward, y left, metres; the robot turns about
/// its origin.
///
/// It lives in core, next to Parameters, because a parameters file (core's) names a model or
/// gives one; only sim/ gives the footprint its geometry.
struct RobotModel {
  std::string name = "turtlebot3_burger";
  /// The footprint's corners, robot frame (m), counter-clockwise, convex. Empty: a disc centred on
  /// the origin whose diameter is Parameters::robot_width (the paper's robot, and every run made
  /// before robot models existed).
  std::vector<Eigen::Vector2d> footprint_m;
  /// Grown outwards by this much on every side (m, >= 0); a polygon's sides move out parallel to
  /// themselves (ROS costmaps' footprint_padding), a disc's radius grows.
  double padding_m = 0.0;
  /// The LiDAR's place on the robot (robot frame, m); it looks along the robot's heading.
  double lidar_x_m = 0.0;
  double lidar_y_m = 0.0;
  /// The width the APFM enlarges obstacles by (Parameters::robot_width when the model is named).
  double width_m = 0.2;
  double max_speed_mps = 0.22;          ///< top speed
  double max_turn_rate_rad_s = 2.84;    ///< top turn rate (turn_time max_rate)
  double lidar_range_min_m = 0.0;       ///< a return closer than this is no return
  double lidar_range_max_m = 6.0;       ///< Parameters::range_max when the model is named
  double lidar_angle_min_deg = -179.0;  ///< the sensor's first beam, robot frame
  double lidar_increment_deg = 1.0;
  int lidar_beams = 360;

  bool isDisc() const { return footprint_m.empty(); }
  bool operator==(const RobotModel&) const = default;

  /// Throws apfm::Error naming the field when a value is out of range or the polygon is not a
  /// convex, counter-clockwise polygon of three corners or more.
  void validate() const;
};

/// The models a parameters file can name: turtlebot3_burger (the default, the paper's robot:
/// a 0.2 m disc, its 360-beam LiDAR at the centre), turtlebot3_waffle, jackal (BARN's: footprint
/// 0.42 x 0.33 m, 2.0 m/s, a SICK LMS1xx of 720 beams over 270 degrees, both ends included,
/// 0.1 to 30 m). Throws apfm::Error listing the names for another.
const RobotModel& robotModelByName(const std::string& name);
std::vector<std::string> robotModelNames();

}  // namespace apfm
