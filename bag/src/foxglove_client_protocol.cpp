#include "apfm/bag/foxglove_client_protocol.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "apfm/bag/bag_info.h"
#include "apfm/bag/bag_run.h"
#include "apfm/bag/ros_messages.h"
#include "apfm/error.h"
#include "apfm/quoted.h"

namespace apfm::bag {
namespace {

using Kind = FoxgloveMessage::Kind;

// The opcodes of the spec's binary messages the server sends (Message Data; Time is ignored).
constexpr std::uint8_t kMessageData = 1;
// opcode, subscription id (uint32 LE), receive timestamp (uint64 LE, nanoseconds).
constexpr std::size_t kMessageDataHeader = 1 + 4 + 8;

std::uint64_t readLe(std::span<const std::byte> data, std::size_t at, std::size_t bytes) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) {
    v |= static_cast<std::uint64_t>(std::to_integer<std::uint8_t>(data[at + i])) << (8 * i);
  }
  return v;
}

std::string stringField(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

bool decodableSchema(const FoxgloveChannel& c) {
  // foxglove_bridge sends ROS 2 definitions as ros2msg (or ros2idl for IDL-only types): the CDR
  // layout of a LaserScan or Odometry is the same either way.
  return c.encoding == "cdr" && (c.schema_encoding.empty() || c.schema_encoding == "ros2msg" ||
                                 c.schema_encoding == "ros2idl");
}

}  // namespace

std::vector<std::string> FoxgloveClientProtocol::subprotocols() {
  return {kSdkSubprotocol, kWebsocketSubprotocol};
}

FoxgloveClientProtocol::FoxgloveClientProtocol(TopicChoice choice, std::string source)
    : choice_(std::move(choice)), source_(std::move(source)) {
  reset();
}

void FoxgloveClientProtocol::reset() {
  server_info_ = false;
  server_name_.clear();
  channels_.clear();
  subscriptions_.clear();
  ended_.clear();
  no_scan_reason_ = source_ + ": no serverInfo received";
}

void FoxgloveClientProtocol::refuse(const std::string& what) {
  ++refused_;
  last_refusal_ = source_ + ": " + what;
}

const FoxgloveChannel* FoxgloveClientProtocol::scanChannel() const {
  const auto id = subscriptionOf(Kind::kScan);
  return id ? &channels_.at(subscriptions_.at(*id).channel) : nullptr;
}

const FoxgloveChannel* FoxgloveClientProtocol::odomChannel() const {
  const auto id = subscriptionOf(Kind::kOdometry);
  return id ? &channels_.at(subscriptions_.at(*id).channel) : nullptr;
}

std::optional<std::uint32_t> FoxgloveClientProtocol::subscriptionOf(Kind kind) const {
  for (const auto& [id, sub] : subscriptions_) {
    if (sub.kind == kind) return id;
  }
  return std::nullopt;
}

std::vector<std::string> FoxgloveClientProtocol::onText(std::string_view text) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  const bool object = !j.is_discarded() && j.is_object() && j.contains("op") && j["op"].is_string();
  if (!server_info_) {
    if (!object || j["op"] != "serverInfo") {
      throw Error(source_ + ": not a Foxglove WebSocket server (its first message is " +
                  (object ? "op " + quotedExcerpt(j["op"].get<std::string>())
                          : std::string("not a JSON object with an op")) +
                  ", not serverInfo)");
    }
  }
  if (!object) {
    refuse("a text message that is not a JSON object with an op; skipped");
    return {};
  }
  const std::string op = j["op"].get<std::string>();
  if (op == "serverInfo") {
    server_info_ = true;
    server_name_ = stringField(j, "name");
    return choose();
  }
  if (op == "status") {
    last_status_ = stringField(j, "message");
    return {};
  }
  if (op == "advertise") {
    const auto list = j.find("channels");
    if (list == j.end() || !list->is_array()) {
      refuse("advertise without a channels array; skipped");
      return {};
    }
    for (const nlohmann::json& c : *list) {
      if (!c.is_object() || !c.contains("id") || !c["id"].is_number_unsigned() ||
          c["id"].get<std::uint64_t>() > 0xffffffffu) {
        refuse("advertise: a channel without an id; skipped");
        continue;
      }
      FoxgloveChannel channel;
      channel.id = c["id"].get<std::uint32_t>();
      channel.topic = stringField(c, "topic");
      channel.encoding = stringField(c, "encoding");
      channel.schema_name = stringField(c, "schemaName");
      channel.schema_encoding = stringField(c, "schemaEncoding");
      channel.schema = stringField(c, "schema");
      // A channel advertised again replaces the old: its subscription, if any, ends.
      for (auto it = subscriptions_.begin(); it != subscriptions_.end();) {
        if (it->second.channel == channel.id) {
          ended_.insert(it->first);
          it = subscriptions_.erase(it);
        } else {
          ++it;
        }
      }
      channels_[channel.id] = std::move(channel);
    }
    return choose();
  }
  if (op == "unadvertise") {
    const auto ids = j.find("channelIds");
    if (ids == j.end() || !ids->is_array()) {
      refuse("unadvertise without a channelIds array; skipped");
      return {};
    }
    for (const nlohmann::json& id : *ids) {
      if (!id.is_number_unsigned()) continue;
      const auto channel = id.get<std::uint64_t>();
      channels_.erase(static_cast<std::uint32_t>(channel));
      // The server ends a removed channel's subscriptions itself: nothing to send for them.
      for (auto it = subscriptions_.begin(); it != subscriptions_.end();) {
        if (it->second.channel == channel) {
          ended_.insert(it->first);
          it = subscriptions_.erase(it);
        } else {
          ++it;
        }
      }
    }
    return choose();
  }
  // Parameters, services, connection graph...: nothing this client asked for.
  return {};
}

std::vector<std::string> FoxgloveClientProtocol::choose() {
  if (!server_info_) return {};
  // The decodable channels as a bag's topics, so that the bag's rules choose among them.
  BagInfo info;
  std::vector<std::uint32_t> ids;
  for (const auto& [id, c] : channels_) {
    if (!decodableSchema(c)) continue;
    info.topics.push_back(TopicInfo{c.topic, c.schema_name, 0});
    ids.push_back(id);
  }
  const auto pick = [&](const std::string& wanted, const char* type, const char* fallback,
                        const char* option, bool required) -> std::optional<std::uint32_t> {
    try {
      const auto at =
          chooseTopic(info, wanted, type, fallback, option, source_, required, "on the server");
      if (at) return ids[*at];
      return std::nullopt;
    } catch (const Error&) {
      // A topic that is there with another type, or several and none chosen, will not change
      // by waiting; a topic not there yet may be advertised later.
      const bool there = std::any_of(info.topics.begin(), info.topics.end(),
                                     [&](const TopicInfo& t) { return t.name == wanted; });
      const auto of_type = std::count_if(info.topics.begin(), info.topics.end(),
                                         [&](const TopicInfo& t) { return isType(t.type, type); });
      if ((!wanted.empty() && there) || (wanted.empty() && of_type > 1)) throw;
      if (required) throw;
      return std::nullopt;
    }
  };
  std::optional<std::uint32_t> scan;
  try {
    scan = pick(choice_.scan_topic, kLaserScanType, "/scan", "--scan-topic", true);
    no_scan_reason_.clear();
  } catch (const Error& e) {
    const std::string what = e.what();
    const bool there = std::any_of(info.topics.begin(), info.topics.end(), [&](const TopicInfo& t) {
      return t.name == choice_.scan_topic;
    });
    const auto scans =
        std::count_if(info.topics.begin(), info.topics.end(),
                      [&](const TopicInfo& t) { return isType(t.type, kLaserScanType); });
    if ((!choice_.scan_topic.empty() && there) || (choice_.scan_topic.empty() && scans > 1)) throw;
    no_scan_reason_ = what;
  }
  const std::optional<std::uint32_t> odom =
      pick(choice_.odom_topic, kOdometryType, "/odom", "--odom-topic", false);

  std::vector<std::string> out;
  nlohmann::json unsubscribe = nlohmann::json::array();
  nlohmann::json subscribe = nlohmann::json::array();
  for (const auto& [kind, channel] :
       {std::pair{Kind::kScan, scan}, std::pair{Kind::kOdometry, odom}}) {
    const auto current = subscriptionOf(kind);
    if (current && channel && subscriptions_.at(*current).channel == *channel) continue;
    if (current) {
      unsubscribe.push_back(*current);
      ended_.insert(*current);
      subscriptions_.erase(*current);
    }
    if (channel) {
      const std::uint32_t id = next_subscription_++;
      subscriptions_[id] = Subscription{*channel, kind};
      subscribe.push_back({{"id", id}, {"channelId", *channel}});
    }
  }
  if (!unsubscribe.empty()) {
    out.push_back(nlohmann::json{{"op", "unsubscribe"}, {"subscriptionIds", unsubscribe}}.dump());
  }
  if (!subscribe.empty()) {
    out.push_back(nlohmann::json{{"op", "subscribe"}, {"subscriptions", subscribe}}.dump());
  }
  return out;
}

FoxgloveMessage FoxgloveClientProtocol::onBinary(std::span<const std::byte> data) {
  if (!server_info_) {
    throw Error(source_ +
                ": not a Foxglove WebSocket server (a binary message came before "
                "serverInfo)");
  }
  FoxgloveMessage out;
  if (data.empty()) {
    refuse("an empty binary message; skipped");
    return out;
  }
  const auto opcode = std::to_integer<std::uint8_t>(data[0]);
  // Time and the opcodes of capabilities this client did not ask for carry nothing it shows.
  if (opcode != kMessageData) return out;
  if (data.size() < kMessageDataHeader) {
    refuse("a message data of " + std::to_string(data.size()) +
           " bytes, shorter than its 13-byte header; skipped");
    return out;
  }
  const auto subscription = static_cast<std::uint32_t>(readLe(data, 1, 4));
  const auto timestamp = readLe(data, 5, 8);
  const auto sub = subscriptions_.find(subscription);
  if (sub == subscriptions_.end()) {
    if (!ended_.count(subscription)) {
      refuse("a message for subscription " + std::to_string(subscription) +
             ", which this client never made; skipped");
    }
    return out;
  }
  const FoxgloveChannel& channel = channels_.at(sub->second.channel);
  out.payload = data.subspan(kMessageDataHeader);
  out.channel = &channel;
  try {
    if (sub->second.kind == Kind::kScan) {
      const LaserScanMessage m = decodeLaserScan(out.payload);
      out.scan = scanFromMessage(m);
      out.stamp_ns = m.stamp.isZero() ? static_cast<std::int64_t>(timestamp) : m.stamp.ns();
    } else {
      const OdometryMessage m = decodeOdometry(out.payload);
      out.pose_world = Pose2D{m.position_m.x, m.position_m.y, m.orientation.yawRad()};
      out.stamp_ns = m.stamp.isZero() ? static_cast<std::int64_t>(timestamp) : m.stamp.ns();
    }
  } catch (const CdrError& e) {
    refuse(channel.topic + " message: " + e.what + "; skipped");
    return FoxgloveMessage{};
  }
  out.kind = sub->second.kind;
  return out;
}

}  // namespace apfm::bag
