#pragma once

namespace apfm {

/// A planar pose in the world frame (x right, y up; metres) with its heading (radians,
/// counter-clockwise from +x).
struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  bool operator==(const Pose2D&) const = default;
};

}  // namespace apfm
