#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace apfm::bag {

/// builtin_interfaces/msg/Time as nanoseconds since the epoch (or since the run's start).
struct RosTime {
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::int64_t ns() const { return std::int64_t{sec} * 1'000'000'000 + nanosec; }
  bool isZero() const { return sec == 0 && nanosec == 0; }
};

/// sensor_msgs/msg/LaserScan, the parts the APFM uses (ranges as float32, as sent).
struct LaserScanMessage {
  RosTime stamp;
  std::string frame_id;
  float angle_min_rad = 0, angle_max_rad = 0, angle_increment_rad = 0;
  float time_increment_s = 0, scan_time_s = 0;
  float range_min_m = 0, range_max_m = 0;
  std::vector<float> ranges_m;
  std::vector<float> intensities;
};

struct Vector3 {
  double x = 0, y = 0, z = 0;
};
struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
  /// Rotation about z (radians, counter-clockwise), the planar heading the quaternion gives.
  double yawRad() const;
};

/// nav_msgs/msg/Odometry without the covariances and twist (read past, not kept).
struct OdometryMessage {
  RosTime stamp;
  std::string frame_id, child_frame_id;
  Vector3 position_m;
  Quaternion orientation;
  Vector3 linear_mps, angular_radps;
};

/// geometry_msgs/msg/Twist.
struct TwistMessage {
  Vector3 linear_mps, angular_radps;
};

/// One geometry_msgs/msg/TransformStamped of a tf2_msgs/msg/TFMessage.
struct TransformMessage {
  RosTime stamp;
  std::string frame_id, child_frame_id;
  Vector3 translation_m;
  Quaternion rotation;
};
using TfMessage = std::vector<TransformMessage>;

/// geometry_msgs/msg/PoseStamped.
struct PoseStampedMessage {
  RosTime stamp;
  std::string frame_id;
  Vector3 position_m;
  Quaternion orientation;
};

/// apfm_msgs/msg/Fields, the fields of one frame of our MCAP recordings (MCAP_LAYOUT): one
/// value per beam from angle_min by angle_increment (radians, robot frame), NaN where a frame
/// had no value there; the fields widened to double whether the file holds float32 or float64.
struct FieldsObstacle {
  double center_rad = 0, width_rad = 0, distance_m = 0, sigma_rad = 0, amplitude = 0;
  std::uint32_t first_beam = 0, count = 0;
};
struct FieldsMessage {
  RosTime stamp;
  std::string frame_id;
  double angle_min_rad = 0, angle_increment_rad = 0;
  std::vector<double> repulsive, attractive, total;
  double safe_angle_rad = 0;
  std::vector<FieldsObstacle> obstacles;
};

/// Decoders of CDR messages (the whole serialized message, encapsulation header first). Each
/// throws CdrError when the buffer is shorter than its lengths say or its encapsulation is one
/// that is not supported.
struct CdrError {
  std::string what;
};
LaserScanMessage decodeLaserScan(std::span<const std::byte> data);
OdometryMessage decodeOdometry(std::span<const std::byte> data);
TwistMessage decodeTwist(std::span<const std::byte> data);
TfMessage decodeTfMessage(std::span<const std::byte> data);
PoseStampedMessage decodePoseStamped(std::span<const std::byte> data);
/// `float32_fields`: the file's schema is Fields layout 2 (fieldsAreFloat32), else layout 1.
FieldsMessage decodeFields(std::span<const std::byte> data, bool float32_fields);

}  // namespace apfm::bag
