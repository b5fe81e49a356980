#include "apfm/bag/ros_messages.h"

#include <cmath>
#include <stdexcept>

#include "apfm/bag/cdr_reader.h"
#include "apfm/scan.h"

namespace apfm::bag {
namespace {

// In delimited XCDR2 every (appendable) struct starts with a DHEADER; CdrReader::delimiter()
// reads it there and does nothing in the plain encodings.
RosTime readTime(CdrReader& r) {
  r.delimiter();
  RosTime t;
  t.sec = r.i32();
  t.nanosec = r.u32();
  return t;
}

void readHeader(CdrReader& r, RosTime& stamp, std::string& frame_id) {
  r.delimiter();
  stamp = readTime(r);
  frame_id = r.string();
}

Vector3 readVector3(CdrReader& r) {
  r.delimiter();
  Vector3 v;
  v.x = r.f64();
  v.y = r.f64();
  v.z = r.f64();
  return v;
}

Quaternion readQuaternion(CdrReader& r) {
  r.delimiter();
  Quaternion q;
  q.x = r.f64();
  q.y = r.f64();
  q.z = r.f64();
  q.w = r.f64();
  return q;
}

template <typename Fn>
auto decode(std::span<const std::byte> data, Fn fn) {
  try {
    CdrReader r(data);
    return fn(r);
  } catch (const CdrReader::Short& s) {
    throw CdrError{"CDR shorter than its contents (at byte " + std::to_string(s.offset) + " of " +
                   std::to_string(data.size()) + ")"};
  } catch (const std::invalid_argument& e) {
    throw CdrError{e.what()};
  }
}

}  // namespace

double Quaternion::yawRad() const {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

LaserScanMessage decodeLaserScan(std::span<const std::byte> data) {
  return decode(data, [](CdrReader& r) {
    LaserScanMessage m;
    r.delimiter();
    readHeader(r, m.stamp, m.frame_id);
    m.angle_min_rad = r.f32();
    m.angle_max_rad = r.f32();
    m.angle_increment_rad = r.f32();
    m.time_increment_s = r.f32();
    m.scan_time_s = r.f32();
    m.range_min_m = r.f32();
    m.range_max_m = r.f32();
    r.f32Sequence(m.ranges_m, kMaxScanBeams);
    r.f32Sequence(m.intensities, kMaxScanBeams);
    return m;
  });
}

OdometryMessage decodeOdometry(std::span<const std::byte> data) {
  return decode(data, [](CdrReader& r) {
    OdometryMessage m;
    r.delimiter();
    readHeader(r, m.stamp, m.frame_id);
    m.child_frame_id = r.string();
    r.delimiter();  // PoseWithCovariance
    r.delimiter();  // Pose
    m.position_m = readVector3(r);
    m.orientation = readQuaternion(r);
    r.skipF64s(36);  // covariance
    r.delimiter();   // TwistWithCovariance
    r.delimiter();   // Twist
    m.linear_mps = readVector3(r);
    m.angular_radps = readVector3(r);
    r.skipF64s(36);  // covariance
    return m;
  });
}

TwistMessage decodeTwist(std::span<const std::byte> data) {
  return decode(data, [](CdrReader& r) {
    TwistMessage m;
    r.delimiter();
    m.linear_mps = readVector3(r);
    m.angular_radps = readVector3(r);
    return m;
  });
}

TfMessage decodeTfMessage(std::span<const std::byte> data) {
  return decode(data, [](CdrReader& r) {
    r.delimiter();
    r.delimiter();  // the sequence of structs
    // The smallest TransformStamped is well over 8 bytes: the count is checked against that.
    const std::uint32_t n = r.sequenceLength(8);
    TfMessage m;
    m.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      TransformMessage t;
      r.delimiter();
      readHeader(r, t.stamp, t.frame_id);
      t.child_frame_id = r.string();
      r.delimiter();  // Transform
      t.translation_m = readVector3(r);
      t.rotation = readQuaternion(r);
      m.push_back(std::move(t));
    }
    return m;
  });
}

PoseStampedMessage decodePoseStamped(std::span<const std::byte> data) {
  return decode(data, [](CdrReader& r) {
    PoseStampedMessage m;
    r.delimiter();
    readHeader(r, m.stamp, m.frame_id);
    r.delimiter();  // Pose
    m.position_m = readVector3(r);
    m.orientation = readQuaternion(r);
    return m;
  });
}

FieldsMessage decodeFields(std::span<const std::byte> data, bool float32_fields) {
  return decode(data, [float32_fields](CdrReader& r) {
    FieldsMessage m;
    r.delimiter();
    readHeader(r, m.stamp, m.frame_id);
    m.angle_min_rad = r.f64();
    m.angle_increment_rad = r.f64();
    std::vector<float> narrow;
    for (std::vector<double>* field : {&m.repulsive, &m.attractive, &m.total}) {
      if (float32_fields) {
        r.f32Sequence(narrow);
        field->assign(narrow.begin(), narrow.end());
      } else {
        r.f64Sequence(*field);
      }
    }
    m.safe_angle_rad = r.f64();
    r.delimiter();
    // Each obstacle is at least 48 bytes: the count is checked against that.
    const std::uint32_t n = r.sequenceLength(48);
    m.obstacles.resize(n);
    for (FieldsObstacle& o : m.obstacles) {
      r.delimiter();
      o.center_rad = r.f64();
      o.width_rad = r.f64();
      o.distance_m = r.f64();
      o.sigma_rad = r.f64();
      o.amplitude = r.f64();
      o.first_beam = r.u32();
      o.count = r.u32();
    }
    return m;
  });
}

}  // namespace apfm::bag
