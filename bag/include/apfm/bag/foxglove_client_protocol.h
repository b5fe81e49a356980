#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "apfm/bag/topic_choice.h"
#include "apfm/pose2d.h"
#include "apfm/scan.h"

namespace apfm::bag {

/// One channel a Foxglove WebSocket server advertised (its `advertise` entry).
struct FoxgloveChannel {
  std::uint32_t id = 0;
  std::string topic;
  std::string encoding;         ///< message encoding: only "cdr" channels are decoded
  std::string schema_name;      ///< the ROS type, "sensor_msgs/msg/LaserScan"
  std::string schema_encoding;  ///< "ros2msg" (foxglove_bridge), "" when the server left it out
  std::string schema;           ///< the ros2msg definition text
};

/// What one binary message gave.
struct FoxgloveMessage {
  enum class Kind { kNone, kScan, kOdometry };
  Kind kind = Kind::kNone;
  /// The message's header stamp (nanoseconds since the epoch), or the server's timestamp of the
  /// message when the stamp is 0 (as a bag's log time stands in for it).
  std::int64_t stamp_ns = 0;
  Scan scan;                           ///< kScan: the LaserScan, REP 117 applied (scanFromMessage)
  Pose2D pose_world;                   ///< kOdometry: the odometry's planar pose (metres, radians)
  std::span<const std::byte> payload;  ///< the CDR message as received (valid as the input)
  const FoxgloveChannel* channel = nullptr;  ///< valid until the next text message
};

/// The client side of the Foxglove WebSocket protocol (github.com/foxglove/ws-protocol,
/// docs/spec.md) as foxglove_bridge speaks it, without the socket: the caller hands in every text
/// and binary message the server sends and sends the texts handed back. Channels are chosen as a
/// bag's topics are (chooseTopic: `--scan-topic`, else the only LaserScan, else `/scan`;
/// odometry likewise and optional), among the `cdr` channels; they are chosen again at every
/// advertise and unadvertise, subscribing to the new and unsubscribing from the old. Messages are
/// decoded with the bag readers' CDR decoders; one that does not decode (bad CDR, a header that
/// is cut short, an unknown subscription) is refused, counted and its reason kept, never thrown.
class FoxgloveClientProtocol {
 public:
  /// foxglove_bridge 3.x accepts only the first, older bridges and @foxglove/ws-protocol only the
  /// second: both are offered, the newer first.
  static constexpr const char* kSdkSubprotocol = "foxglove.sdk.v1";
  static constexpr const char* kWebsocketSubprotocol = "foxglove.websocket.v1";
  static std::vector<std::string> subprotocols();

  /// `source` names the server in every message (its URL).
  FoxgloveClientProtocol(TopicChoice choice, std::string source);

  /// A new connection: channels and subscriptions are forgotten (the counts stay).
  void reset();

  /// The server's text message `text`; returns the texts to send back, in order. Throws
  /// apfm::Error, one line naming the source, when the server is no Foxglove server (its first
  /// message is not a serverInfo JSON object) or the channels cannot be chosen whatever comes
  /// later (the chosen scan topic has another type; several LaserScan channels and none chosen).
  /// A later text that is not JSON is refused and counted.
  std::vector<std::string> onText(std::string_view text);
  /// The server's binary message. Throws apfm::Error when it comes before serverInfo.
  FoxgloveMessage onBinary(std::span<const std::byte> data);

  bool hasServerInfo() const { return server_info_; }
  const std::string& serverName() const { return server_name_; }
  /// The subscribed channels (none before a LaserScan channel is chosen).
  const FoxgloveChannel* scanChannel() const;
  const FoxgloveChannel* odomChannel() const;
  /// Why no LaserScan channel is subscribed: chooseTopic's line ("<source>: no
  /// sensor_msgs/msg/LaserScan topic on the server (its topics: ...)"); "" when one is.
  const std::string& noScanReason() const { return no_scan_reason_; }
  /// Messages refused so far, and the last one's reason (one line naming the source).
  std::uint64_t refused() const { return refused_; }
  const std::string& lastRefusal() const { return last_refusal_; }
  /// The last `status` message the server sent ("" before any).
  const std::string& lastStatus() const { return last_status_; }

 private:
  struct Subscription {
    std::uint32_t channel = 0;
    FoxgloveMessage::Kind kind = FoxgloveMessage::Kind::kNone;
  };
  void refuse(const std::string& what);
  /// Chooses the channels again and returns the subscribe/unsubscribe texts that follow.
  std::vector<std::string> choose();
  std::optional<std::uint32_t> subscriptionOf(FoxgloveMessage::Kind kind) const;

  TopicChoice choice_;
  std::string source_;
  bool server_info_ = false;
  std::string server_name_;
  std::map<std::uint32_t, FoxgloveChannel> channels_;
  std::map<std::uint32_t, Subscription> subscriptions_;
  std::set<std::uint32_t> ended_;  ///< unsubscribed: their messages in flight are not refusals
  std::uint32_t next_subscription_ = 1;
  std::string no_scan_reason_;
  std::uint64_t refused_ = 0;
  std::string last_refusal_;
  std::string last_status_;
};

}  // namespace apfm::bag
