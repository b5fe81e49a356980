#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "apfm/obstacle.h"
#include "apfm/pose2d.h"
#include "apfm/scan.h"

namespace apfm {

/// One sample of a field as a forces file holds it: angle in degrees (as written, -179..180 or
/// 0..359) and the magnitude.
struct FieldSample {
  double angle_deg = 0.0;
  double magnitude = 0.0;
  bool operator==(const FieldSample&) const = default;
};
using FieldSeries = std::vector<FieldSample>;

/// One scan of a run, as recorded or as read back from a forces file. A file of the paper's ROS 2
/// node has only the fields (and maybe the scan): everything else is optional.
struct Frame {
  FieldSeries repulsive;
  FieldSeries attractive;
  FieldSeries total;
  std::optional<Scan> scan;              ///< from the file's `lidar`, when it has one
  std::optional<double> time_s;          ///< seconds since the first scan
  std::optional<Pose2D> pose_world;      ///< where the scan was taken
  std::optional<double> safe_angle_deg;  ///< robot frame, (-180, 180]
  std::optional<std::vector<Obstacle>> obstacles;
  /// The velocity command applied after this frame's scan (a DWA's or an exec planner's v/w,
  /// clamped to the robot's limits): forward m/s and turn rad/s.
  std::optional<double> command_v_mps;
  std::optional<double> command_w_rad_s;
  /// Named values the method reported at this frame (an exec planner's "debug", a baseline's
  /// internals), in its order.
  std::vector<std::pair<std::string, double>> debug;
};

}  // namespace apfm
