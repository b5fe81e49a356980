#include "apfm/sim/room_file.h"

#include <gtest/gtest.h>

#include "apfm/angles.h"
#include "apfm/json_file.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/room_loader.h"
#include "temp_files.h"

namespace apfm::sim {
namespace {

using test::errorOf;

Room parse(const std::string& text) {
  return roomFromJson(parseJsonText(text, "room.json"), JsonPath("room.json"));
}

std::string errorFor(const std::string& text) {
  return errorOf([&] { parse(text); });
}

TEST(RoomFile, ReadsEveryPart) {
  const Room room = parse(R"({
    "room": {"width": 7.4, "height": 6},
    "start": {"x": -1, "y": 0.5, "yaw_deg": 90},
    "goal": {"x": 3.0, "y": 0.0},
    "obstacles": [
      {"type": "cylinder", "x": 0.75, "y": 0.36, "radius": 0.22},
      {"type": "box", "x": -0.6, "y": -0.6, "width": 0.5, "height": 0.25, "yaw_deg": 30},
      {"type": "segment", "x1": 2, "y1": -1, "x2": 2, "y2": 1}]})");
  ASSERT_TRUE(room.walls().has_value());
  EXPECT_EQ(room.walls()->width_m, 7.4);
  EXPECT_EQ(room.start().x_m, -1.0);
  EXPECT_NEAR(room.start().yaw_rad, kPi / 2, 1e-15);
  ASSERT_TRUE(room.goal().has_value());
  EXPECT_EQ(room.obstacles().size(), 3u);
  EXPECT_EQ(room.shapes().size(), 7u);  // four walls first
  EXPECT_EQ(room.shapes()[0]->kind(), ShapeKind::kSegment);
  const auto* box = dynamic_cast<const Box*>(room.obstacles()[1].get());
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->heightM(), 0.25);
}

TEST(RoomFile, WritesBackWhatItRead) {
  const std::string text = R"({"room": {"width": 5, "height": 4},
    "start": {"x": 0.5, "y": -0.5, "yaw_deg": 0}, "goal": {"x": 2, "y": 1},
    "obstacles": [{"type": "box", "x": 1, "y": 1, "width": 0.5, "height": 0.2, "yaw_deg": 15},
                  {"type": "cylinder", "x": -1, "y": 1, "radius": 0.3}]})";
  const nlohmann::json once = roomToJson(parse(text));
  EXPECT_EQ(once, parseJsonText(text, "x"));
  EXPECT_EQ(roomToJson(roomFromJson(once, JsonPath("again"))), once);
}

TEST(Room, ReplaceAndRemoveKeepTheOrderAndTheDerivedLists) {
  Room room = parse(R"({"room": {"width": 6, "height": 6}, "start": {"x": 0, "y": 0},
    "obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radius": 0.2},
                  {"type": "box", "x": -1, "y": 1, "width": 0.4, "height": 0.4},
                  {"type": "cylinder", "x": 2, "y": -2, "radius": 0.3}]})");
  room.replaceObstacle(
      1, std::make_shared<Cylinder>(Eigen::Vector2d(-1, 1), 0.25, Eigen::Vector2d(0.5, 0)));
  ASSERT_EQ(room.obstacles().size(), 3u);
  EXPECT_EQ(room.obstacles()[1]->kind(), ShapeKind::kCylinder);
  EXPECT_TRUE(room.hasMovingObstacles());
  EXPECT_EQ(room.shapes().size(), 4u + 3u);  // the four walls first
  EXPECT_EQ(room.shapes()[5], room.obstacles()[1]);

  room.removeObstacle(0);
  ASSERT_EQ(room.obstacles().size(), 2u);
  EXPECT_EQ(static_cast<const Cylinder&>(*room.obstacles()[0]).radiusM(), 0.25);
  EXPECT_EQ(room.movingCylinders().size(), 1u);
  EXPECT_EQ(room.staticShapes().size(), 4u + 1u);
  room.removeObstacle(0);
  EXPECT_FALSE(room.hasMovingObstacles());
  EXPECT_THROW(room.removeObstacle(1), std::out_of_range);
  EXPECT_THROW(room.replaceObstacle(5, room.obstacles()[0]), std::out_of_range);
  EXPECT_DOUBLE_EQ(room.clearance(Eigen::Vector2d(2, -1)), 0.7);
}

TEST(RoomFile, OptionalPartsDefault) {
  const Room room = parse(R"({"obstacles": []})");
  EXPECT_FALSE(room.walls().has_value());
  EXPECT_FALSE(room.goal().has_value());
  EXPECT_EQ(room.start(), Pose2D{});
  EXPECT_TRUE(room.shapes().empty());
}

TEST(RoomFile, ErrorsNameThePlace) {
  EXPECT_EQ(errorFor(R"({"obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radious": 1}]})"),
            "room.json: obstacles[0].radious: unknown key 'radious'");
  EXPECT_NE(errorFor(R"({"obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radius": -1}]})")
                .find("room.json: obstacles[0].radius: must be positive"),
            std::string::npos);
  EXPECT_NE(errorFor(R"({"room": {"width": 0, "height": 2}})").find("room.json: room.width:"),
            std::string::npos);
  EXPECT_NE(
      errorFor(R"({"obstacles": [{"type": "box", "x": 1, "y": 1, "width": 1, "height": -2}]})")
          .find("obstacles[0].height: must be positive"),
      std::string::npos);
  EXPECT_NE(errorFor(R"({"obstacles": [{"x": 3, "y": 3, "type": "sphere", "radius": 1}]})")
                .find("room.json: obstacles[0].type: unknown obstacle type \"sphere\""),
            std::string::npos);
  EXPECT_NE(errorFor(R"({"rooom": {}})").find("room.json: rooom: unknown key 'rooom'"),
            std::string::npos);
  EXPECT_NE(errorFor(R"({"start": {"x": "one", "y": 0}})").find("room.json: start.x:"),
            std::string::npos);
  EXPECT_NE(errorFor(R"({"obstacles": {}})").find("room.json: obstacles:"), std::string::npos);
}

TEST(RoomFile, StartMustBeFree) {
  EXPECT_EQ(errorFor(R"({"start": {"x": 1, "y": 1},
      "obstacles": [{"type": "box", "x": 0, "y": 0, "width": 1, "height": 1},
                    {"type": "cylinder", "x": 1.1, "y": 1.1, "radius": 0.5}]})"),
            "room.json: start: inside obstacles[1] (a cylinder)");
  EXPECT_EQ(errorFor(R"({"room": {"width": 2, "height": 2}, "start": {"x": 1.5, "y": 0}})"),
            "room.json: start: outside the room");
  EXPECT_EQ(errorFor(R"({"room": {"width": 2, "height": 2}, "goal": {"x": 0, "y": -3}})"),
            "room.json: goal: outside the room");
}

TEST(RoomLoader, PicksTheReaderByExtension) {
  EXPECT_TRUE(isWorldFile("a/b.sdf"));
  EXPECT_TRUE(isWorldFile("B.WORLD"));
  EXPECT_FALSE(isWorldFile("room.json"));
  const Room room = loadRoom(APFM_SAMPLES_DIR "/rooms/corridor.json");
  EXPECT_TRUE(room.walls().has_value());
  std::vector<std::string> warnings;
  const Room world = loadRoom(APFM_SIM_TEST_DATA "/state_world.sdf", Parameters{}, "", &warnings);
  EXPECT_EQ(world.obstacles().size(), 3u);
  EXPECT_NE(errorOf([] { loadRoom("/nonexistent/room.json"); }).find("/nonexistent/room.json"),
            std::string::npos);
}

}  // namespace
}  // namespace apfm::sim
