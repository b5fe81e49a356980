// The Foxglove WebSocket protocol's client side without a socket: serverInfo, advertise,
// unadvertise, the subscriptions sent back, the Message Data layout, and everything refused.
#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

#include "apfm/bag/foxglove_client_protocol.h"
#include "apfm/error.h"
#include "cdr_builder.h"

namespace apfm::bag {
namespace {

using Kind = FoxgloveMessage::Kind;
const std::string kUrl = "ws://robot:8765";

std::string serverInfo() { return R"({"op":"serverInfo","name":"bridge","capabilities":[]})"; }

nlohmann::json channel(std::uint32_t id, const std::string& topic, const std::string& type,
                       const std::string& encoding = "cdr") {
  return {{"id", id},
          {"topic", topic},
          {"encoding", encoding},
          {"schemaName", type},
          {"schemaEncoding", "ros2msg"},
          {"schema", "float32 x"}};
}

// A vector, not a braced json: nlohmann takes a one-element braced list as that element.
std::string advertise(const std::vector<nlohmann::json>& channels) {
  nlohmann::json j = {{"op", "advertise"}};
  j["channels"] = channels;
  return j.dump();
}

std::vector<std::byte> messageData(std::uint32_t subscription, std::uint64_t timestamp,
                                   const std::vector<std::byte>& payload) {
  std::vector<std::byte> out(13);
  out[0] = std::byte{1};
  for (int i = 0; i < 4; ++i)
    out[1 + i] = std::byte(static_cast<std::uint8_t>(subscription >> (8 * i)));
  for (int i = 0; i < 8; ++i)
    out[5 + i] = std::byte(static_cast<std::uint8_t>(timestamp >> (8 * i)));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

/// The subscriptions a subscribe text asks for, as (subscription id, channel id).
std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions(const std::string& text) {
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("op"), "subscribe");
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& s : j.at("subscriptions")) out.emplace_back(s.at("id"), s.at("channelId"));
  return out;
}

TEST(FoxgloveProtocol, OffersTheNewSubprotocolFirstAndTheOldOne) {
  EXPECT_EQ(FoxgloveClientProtocol::subprotocols(),
            (std::vector<std::string>{"foxglove.sdk.v1", "foxglove.websocket.v1"}));
}

TEST(FoxgloveProtocol, AServerWhoseFirstMessageIsNotServerInfoIsNoFoxgloveServer) {
  FoxgloveClientProtocol p({}, kUrl);
  try {
    p.onText(R"({"hello":"world"})");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(kUrl + ": not a Foxglove WebSocket server", 0), 0u)
        << e.what();
  }
  FoxgloveClientProtocol q({}, kUrl);
  EXPECT_THROW(q.onBinary(messageData(1, 0, {})), Error);
}

TEST(FoxgloveProtocol, SubscribesToTheScanAndOdometryAndDecodesTheirMessages) {
  FoxgloveClientProtocol p({}, kUrl);
  EXPECT_TRUE(p.onText(serverInfo()).empty());
  EXPECT_FALSE(p.noScanReason().empty());
  const auto sent = p.onText(advertise({channel(3, "/scan", "sensor_msgs/msg/LaserScan"),
                                        channel(4, "/odom", "nav_msgs/msg/Odometry"),
                                        channel(5, "/cmd_vel", "geometry_msgs/msg/Twist")}));
  ASSERT_EQ(sent.size(), 1u);
  const auto subs = subscriptions(sent[0]);
  ASSERT_EQ(subs.size(), 2u);
  EXPECT_EQ(subs[0].second, 3u);
  EXPECT_EQ(subs[1].second, 4u);
  ASSERT_NE(p.scanChannel(), nullptr);
  EXPECT_EQ(p.scanChannel()->topic, "/scan");
  EXPECT_EQ(p.odomChannel()->topic, "/odom");
  EXPECT_TRUE(p.noScanReason().empty());

  const auto scan = test::laserScanCdr(false, false, 12, 500, -1.0f, 0.5f, {1.0f, 20.0f, 2.0f});
  const FoxgloveMessage m = p.onBinary(messageData(subs[0].first, 99, scan));
  ASSERT_EQ(m.kind, Kind::kScan);
  EXPECT_EQ(m.stamp_ns, 12'000'000'500);
  ASSERT_EQ(m.scan.ranges_m.size(), 3u);
  EXPECT_TRUE(std::isnan(m.scan.ranges_m[1]));  // beyond range_max: no return (REP 117)
  EXPECT_EQ(m.payload.size(), scan.size());
  const FoxgloveMessage o = p.onBinary(
      messageData(subs[1].first, 99, test::odometryCdr(true, true, 3, 0, 1.5, -2.0, 0.25)));
  ASSERT_EQ(o.kind, Kind::kOdometry);
  EXPECT_EQ(o.stamp_ns, 3'000'000'000);
  EXPECT_DOUBLE_EQ(o.pose_world.x_m, 1.5);
  EXPECT_NEAR(o.pose_world.yaw_rad, 0.25, 1e-12);
  // A stamp of 0 takes the server's timestamp, as a bag's log time stands in for it.
  const FoxgloveMessage z = p.onBinary(
      messageData(subs[0].first, 777, test::laserScanCdr(false, true, 0, 0, 0.0f, 0.1f, {1.0f})));
  EXPECT_EQ(z.stamp_ns, 777);
  EXPECT_EQ(p.refused(), 0u);
}

TEST(FoxgloveProtocol, RefusesAndCountsWhatDoesNotDecode) {
  FoxgloveClientProtocol p({}, kUrl);
  p.onText(serverInfo());
  const auto subs =
      subscriptions(p.onText(advertise({channel(1, "/scan", "sensor_msgs/msg/LaserScan")}))[0]);
  auto scan = test::laserScanCdr(false, false, 1, 0, 0.0f, 0.1f, {1.0f, 2.0f});
  scan.resize(scan.size() / 2);
  EXPECT_EQ(p.onBinary(messageData(subs[0].first, 0, scan)).kind, Kind::kNone);
  EXPECT_EQ(p.refused(), 1u);
  EXPECT_NE(p.lastRefusal().find("/scan message: CDR shorter"), std::string::npos)
      << p.lastRefusal();
  EXPECT_EQ(p.onBinary(std::vector<std::byte>(5, std::byte{1})).kind, Kind::kNone);
  EXPECT_EQ(p.onBinary(messageData(42, 0, scan)).kind, Kind::kNone);
  EXPECT_EQ(p.onBinary({}).kind, Kind::kNone);
  EXPECT_TRUE(p.onText("not json").empty());
  EXPECT_EQ(p.refused(), 5u);
  EXPECT_EQ(p.lastRefusal().rfind(kUrl + ": ", 0), 0u);
  // A time message (opcode 2) is no refusal: a capability's message, not asked for.
  std::vector<std::byte> time(9, std::byte{0});
  time[0] = std::byte{2};
  EXPECT_EQ(p.onBinary(time).kind, Kind::kNone);
  EXPECT_EQ(p.refused(), 5u);
  // A zero angle increment with beams: refused as the bag reader refuses it.
  EXPECT_EQ(p.onBinary(messageData(subs[0].first, 0,
                                   test::laserScanCdr(false, false, 1, 0, 0.0f, 0.0f, {1.0f})))
                .kind,
            Kind::kNone);
  EXPECT_EQ(p.refused(), 6u);
}

TEST(FoxgloveProtocol, FollowsUnadvertiseAndNewAdvertise) {
  FoxgloveClientProtocol p({}, kUrl);
  p.onText(serverInfo());
  const auto first =
      subscriptions(p.onText(advertise({channel(1, "/scan", "sensor_msgs/msg/LaserScan")}))[0]);
  EXPECT_TRUE(p.onText(R"({"op":"unadvertise","channelIds":[1]})").empty());
  EXPECT_EQ(p.scanChannel(), nullptr);
  EXPECT_NE(p.noScanReason().find("no sensor_msgs/msg/LaserScan topic on the server"),
            std::string::npos)
      << p.noScanReason();
  // A message of the ended subscription still in flight is no refusal.
  p.onBinary(messageData(first[0].first, 0, test::laserScanCdr(false, false, 1, 0, 0, 0.1f, {1})));
  EXPECT_EQ(p.refused(), 0u);
  const auto again =
      subscriptions(p.onText(advertise({channel(7, "/scan", "sensor_msgs/msg/LaserScan")}))[0]);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].second, 7u);
  EXPECT_NE(again[0].first, first[0].first);
  // A second scan topic named /scan wins over a new one; a chosen one is switched to.
  FoxgloveClientProtocol q({"/front", ""}, kUrl);
  q.onText(serverInfo());
  EXPECT_TRUE(q.onText(advertise({channel(1, "/scan", "sensor_msgs/msg/LaserScan")})).empty());
  const auto front = q.onText(advertise({channel(2, "/front", "sensor_msgs/msg/LaserScan")}));
  ASSERT_EQ(front.size(), 1u);
  EXPECT_EQ(subscriptions(front[0])[0].second, 2u);
}

TEST(FoxgloveProtocol, ChoosesChannelsAsABagsTopics) {
  FoxgloveClientProtocol several({}, kUrl);
  several.onText(serverInfo());
  try {
    several.onText(advertise({channel(1, "/a", "sensor_msgs/msg/LaserScan"),
                              channel(2, "/b", "sensor_msgs/msg/LaserScan")}));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), kUrl +
                                         ": several sensor_msgs/msg/LaserScan topics (/a, /b); "
                                         "choose one with --scan-topic");
  }
  FoxgloveClientProtocol wrong({"/odom", ""}, kUrl);
  wrong.onText(serverInfo());
  EXPECT_THROW(wrong.onText(advertise({channel(1, "/odom", "nav_msgs/msg/Odometry")})), Error);
  // A LaserScan in JSON is not one this client decodes: as if it were not there.
  FoxgloveClientProtocol json({}, kUrl);
  json.onText(serverInfo());
  EXPECT_TRUE(
      json.onText(advertise({channel(1, "/scan", "sensor_msgs/msg/LaserScan", "json")})).empty());
  EXPECT_EQ(json.scanChannel(), nullptr);
  // Odometry is optional: none means frames without poses.
  FoxgloveClientProtocol scan_only({}, kUrl);
  scan_only.onText(serverInfo());
  EXPECT_EQ(subscriptions(
                scan_only.onText(advertise({channel(1, "/scan", "sensor_msgs/msg/LaserScan")}))[0])
                .size(),
            1u);
  EXPECT_EQ(scan_only.odomChannel(), nullptr);
}

}  // namespace
}  // namespace apfm::bag
