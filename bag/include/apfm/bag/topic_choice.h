#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "apfm/bag/bag_info.h"

namespace apfm::bag {

/// The topics the user asked for (empty: choose).
struct TopicChoice {
  std::string scan_topic;
  std::string odom_topic;
};

/// The topics a bag is played from, as indexes into BagInfo::topics.
struct ChosenTopics {
  std::size_t scan = 0;
  std::optional<std::size_t> odom;  ///< none: the frames have no poses
};

inline constexpr const char* kLaserScanType = "sensor_msgs/msg/LaserScan";
inline constexpr const char* kOdometryType = "nav_msgs/msg/Odometry";

/// True when `type` names `ros2_type` ("pkg/msg/Name", or ROS 1's "pkg/Name").
bool isType(const std::string& type, const std::string& ros2_type);

/// The scan topic: `choice.scan_topic`, or else the only LaserScan topic, or else `/scan` among
/// several; odometry likewise (`/odom`), and none is fine. Throws apfm::Error, one line naming
/// `source` and the topic (or listing the candidates): a chosen topic that does not exist or has
/// the wrong type, no LaserScan topic, several and none chosen.
/// One of chooseTopics' two choices: `wanted` (checked: it exists and is a `type`), else the
/// only topic of `type`, else `fallback` among several; none when there is none and it is not
/// `required`. `option` is the option that chooses (`--scan-topic`), `place` where the topics are
/// ("in the bag", "on the server"). Throws apfm::Error as chooseTopics does.
std::optional<std::size_t> chooseTopic(const BagInfo& info, const std::string& wanted,
                                       const char* type, const char* fallback, const char* option,
                                       const std::string& source, bool required,
                                       const char* place = "in the bag");

ChosenTopics chooseTopics(const BagInfo& info, const TopicChoice& choice,
                          const std::string& source);

}  // namespace apfm::bag
