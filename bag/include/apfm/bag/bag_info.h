#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace apfm::bag {

/// One topic of a bag: its name, its ROS type (`sensor_msgs/msg/LaserScan`) and how many
/// messages it holds.
struct TopicInfo {
  std::string name;
  std::string type;
  std::uint64_t count = 0;
};

/// What `apfm inspect` tells of a bag, read from its index or summary where it has one.
struct BagInfo {
  std::string storage;             ///< "sqlite3" or "mcap"
  std::vector<std::string> files;  ///< the storage files, in play order
  std::int64_t start_time_ns = 0;  ///< log time of the first message (0 when empty)
  std::int64_t end_time_ns = 0;    ///< log time of the last message
  std::uint64_t messages = 0;
  std::vector<TopicInfo> topics;  ///< a message's `topic` indexes this list

  double durationS() const { return static_cast<double>(end_time_ns - start_time_ns) * 1e-9; }
};

}  // namespace apfm::bag
