#pragma once

#include <QString>
#include <cstdint>
#include <optional>
#include <string>

namespace apfm::plotter {

/// What the details say of a ROS 2 bag besides its frames: the topics it is played from (as
/// `apfm resolve` and the plotter choose them by default) and the frame its scans are in.
struct BagContext {
  std::string scan_topic;
  std::string scan_type;
  std::string odom_topic;  ///< empty: the bag has no odometry
  std::string odom_type;
  std::string scan_frame_id;  ///< the first scan's header frame_id
};

/// The context of the bag at `path`; none for a file that is no ROS 2 bag (one of our
/// recordings, a JSON file) or a bag that cannot be read (its loading says why). Reads the bag's
/// index and its first scan only.
std::optional<BagContext> readBagContext(const std::string& path);

/// A clock time (ns since the epoch) as ISO 8601 in UTC to the millisecond:
/// "2023-11-14T22:13:20.000Z".
QString isoUtc(std::int64_t ns_since_epoch);

}  // namespace apfm::plotter
