#include "apfm/bag/topic_choice.h"

#include <vector>

#include "apfm/error.h"
#include "apfm/quoted.h"

namespace apfm::bag {
namespace {

// Lists cut to a few names: a bag of 100,000 topics is still a one-line error.
std::string listTopics(const BagInfo& info, const std::vector<std::size_t>& which) {
  std::vector<std::string> names;
  for (std::size_t i : which) names.push_back(info.topics[i].name);
  return joinedList(names);
}

std::string allTopics(const BagInfo& info) {
  std::vector<std::string> names;
  for (const TopicInfo& t : info.topics) names.push_back(t.name + " (" + t.type + ")");
  return names.empty() ? "none" : joinedList(names);
}

}  // namespace

std::optional<std::size_t> chooseTopic(const BagInfo& info, const std::string& wanted,
                                       const char* type, const char* fallback, const char* option,
                                       const std::string& source, bool required,
                                       const char* place) {
  if (!wanted.empty()) {
    for (std::size_t i = 0; i < info.topics.size(); ++i) {
      if (info.topics[i].name != wanted) continue;
      if (!isType(info.topics[i].type, type)) {
        throw Error(source + ": topic " + wanted + " is a " + info.topics[i].type + ", not a " +
                    type);
      }
      return i;
    }
    throw Error(source + ": no topic " + wanted + " " + place + " (its topics: " + allTopics(info) +
                ")");
  }
  std::vector<std::size_t> candidates;
  for (std::size_t i = 0; i < info.topics.size(); ++i) {
    if (isType(info.topics[i].type, type)) candidates.push_back(i);
  }
  if (candidates.size() == 1) return candidates.front();
  for (std::size_t i : candidates) {
    if (info.topics[i].name == fallback) return i;
  }
  if (candidates.empty()) {
    if (!required) return std::nullopt;
    throw Error(source + ": no " + type + " topic " + place + " (its topics: " + allTopics(info) +
                ")");
  }
  throw Error(source + ": several " + type + " topics (" + listTopics(info, candidates) +
              "); choose one with " + option);
}

bool isType(const std::string& type, const std::string& ros2_type) {
  if (type == ros2_type) return true;
  // ROS 1 style names leave out the "msg/" part.
  const auto slash = ros2_type.find("/msg/");
  return slash != std::string::npos &&
         type == ros2_type.substr(0, slash) + "/" + ros2_type.substr(slash + 5);
}

ChosenTopics chooseTopics(const BagInfo& info, const TopicChoice& choice,
                          const std::string& source) {
  ChosenTopics out;
  out.scan =
      *chooseTopic(info, choice.scan_topic, kLaserScanType, "/scan", "--scan-topic", source, true);
  out.odom =
      chooseTopic(info, choice.odom_topic, kOdometryType, "/odom", "--odom-topic", source, false);
  return out;
}

}  // namespace apfm::bag
