#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/lidar.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/robot.h"
#include "apfm/sim/room_file.h"

namespace apfm::sim {
namespace {

Room walledRoom(double side_m) {
  Room room;
  room.setWalls(RoomWalls{side_m, side_m});
  return room;
}

const Cylinder& cylinderAt(const Room& room, std::size_t i) {
  return static_cast<const Cylinder&>(*room.obstacles().at(i));
}

TEST(DynamicObstacles, BounceOffTheWallsAtExactPositions) {
  // Radius 0.5 in a 4 m square: the centre runs in [-1.5, 1.5] on both axes.
  Room room = walledRoom(4.0);
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(0, 0), 0.5, Eigen::Vector2d(1, 0.5)));
  ASSERT_TRUE(room.hasMovingObstacles());
  struct Expected {
    double t, x, y, vx, vy;
  };
  // By hand: x hits the wall x = 1.5 at t = 1.5 and comes back; y hits y = 1.5 at t = 3.
  for (const Expected& e :
       {Expected{0.0, 0.0, 0.0, 1.0, 0.5}, Expected{1.0, 1.0, 0.5, 1.0, 0.5},
        Expected{1.5, 1.5, 0.75, -1.0, 0.5}, Expected{2.0, 1.0, 1.0, -1.0, 0.5},
        Expected{5.0, -1.0, 0.5, 1.0, -0.5}, Expected{9.0, 0.0, -1.5, -1.0, 0.5}}) {
    const Room then = room.at(e.t);
    const Cylinder& c = cylinderAt(then, 0);
    EXPECT_EQ(c.center(), Eigen::Vector2d(e.x, e.y)) << "t = " << e.t;
    EXPECT_EQ(c.velocityMps(), Eigen::Vector2d(e.vx, e.vy)) << "t = " << e.t;
    EXPECT_EQ(c.radiusM(), 0.5);
  }
  // A later room is the world then: going on from it is going on from the start.
  const Room viaTwo = room.at(2.0).at(3.0);
  const Room direct = room.at(5.0);
  EXPECT_EQ(cylinderAt(viaTwo, 0).center(), cylinderAt(direct, 0).center());
}

TEST(DynamicObstacles, NoWallsGoStraightAndStaticRoomsStayTheSame) {
  Room open;
  open.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(1, 2), 0.3, Eigen::Vector2d(-2, 1)));
  const Room openLater = open.at(10.0);
  EXPECT_EQ(cylinderAt(openLater, 0).center(), Eigen::Vector2d(-19, 12));

  Room still = walledRoom(4.0);
  still.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(1, 0), 0.3));
  still.addObstacle(std::make_shared<Box>(Eigen::Vector2d(-1, 0), 0.5, 0.5, 0.0));
  EXPECT_FALSE(still.hasMovingObstacles());
  const Room later = still.at(7.0);
  ASSERT_EQ(later.shapes().size(), still.shapes().size());
  for (std::size_t i = 0; i < still.shapes().size(); ++i) {
    EXPECT_EQ(later.shapes()[i], still.shapes()[i]);  // the very same shapes
  }
  EXPECT_EQ(still.staticShapes().size(), still.shapes().size());
}

TEST(DynamicObstacles, LidarSeesAMovingCylinderWhereItIsAtTheScansTime) {
  Room room;
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(3, -2), 0.5, Eigen::Vector2d(0, 1)));
  Parameters p;
  p.range_max = 10.0;
  Lidar lidar(p);
  const std::size_t ahead = 179;  // 0 degrees
  EXPECT_TRUE(std::isnan(lidar.scan(room, Pose2D{}).ranges_m[ahead]));
  const Scan at2 = lidar.scan(room.at(2.0), Pose2D{});
  EXPECT_EQ(at2.ranges_m[ahead], 2.5);  // centre (3, 0) at t = 2
  EXPECT_TRUE(std::isnan(lidar.scan(room.at(4.0), Pose2D{}).ranges_m[ahead]));

  // The navigator scans the world of each frame's time.
  Room walled = walledRoom(12.0);
  walled.setGoal(Eigen::Vector2d(5, 0));
  walled.addObstacle(
      std::make_shared<Cylinder>(Eigen::Vector2d(3, -4), 0.4, Eigen::Vector2d(0.3, 0.7)));
  Navigator nav(walled, p);
  for (int i = 0; i < 6; ++i) nav.step();
  ASSERT_GE(nav.frames().size(), 6u);
  for (const Frame& f : nav.frames()) {
    const Scan expected = lidar.scan(nav.room().at(*f.time_s), *f.pose_world);
    ASSERT_EQ(f.scan->ranges_m.size(), expected.ranges_m.size());
    for (std::size_t i = 0; i < expected.ranges_m.size(); ++i) {
      if (std::isnan(expected.ranges_m[i])) {
        EXPECT_TRUE(std::isnan(f.scan->ranges_m[i]));
      } else {
        EXPECT_EQ(f.scan->ranges_m[i], expected.ranges_m[i]);
      }
    }
  }
}

TEST(DynamicObstacles, AMovingCylinderRunsIntoAStandingRobot) {
  // Gap 2 - 0.25 - 0.1 = 1.65 m closing at 0.5 m/s: contact at t = 3.3 s.
  Room room;
  room.addObstacle(
      std::make_shared<Cylinder>(Eigen::Vector2d(2, 0), 0.25, Eigen::Vector2d(-0.5, 0)));
  Robot early(0.2);
  const Robot::Move before = early.drive(room, 0.0, 0.0, 3.0);
  EXPECT_FALSE(before.touched);
  EXPECT_EQ(before.elapsed_s, 3.0);
  Robot standing(0.2);
  const Robot::Move hit = standing.drive(room, 0.0, 3.0, 1.0);
  EXPECT_TRUE(hit.touched);
  EXPECT_NEAR(hit.elapsed_s, 0.3, 1e-12);
  EXPECT_EQ(hit.driven_m, 0.0);
  EXPECT_EQ(standing.position(), Eigen::Vector2d(0, 0));
  // Frozen in time (the untimed drive) the cylinder never comes.
  Robot frozen(0.2);
  EXPECT_FALSE(frozen.drive(room, 0.0).touched);

  // Driving towards it at 0.5 m/s, the gap closes at 1 m/s: contact after 1.65 s, 0.825 m.
  Robot driving(0.2);
  const Robot::Move met = driving.drive(room, 1.0, 0.0, 2.0);
  EXPECT_TRUE(met.touched);
  EXPECT_NEAR(met.elapsed_s, 1.65, 1e-12);
  EXPECT_NEAR(met.driven_m, 0.825, 1e-12);
  EXPECT_NEAR((room.at(1.65).obstacles()[0]->distanceTo(driving.position())), 0.1, 1e-12);
}

TEST(DynamicObstacles, ContactAfterABounceDuringOneDrive) {
  // Moving away at 1 m/s, the cylinder bounces off x = 3 (centre 2.75 at t = 0.75) and comes
  // back to touch the robot at the origin when its centre is at 0.35: t = 0.75 + 2.4.
  Room room = walledRoom(6.0);
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(2, 0), 0.25, Eigen::Vector2d(1, 0)));
  Robot robot(0.2);
  const Robot::Move move = robot.drive(room, 0.0, 0.0, 5.0);
  EXPECT_TRUE(move.touched);
  EXPECT_NEAR(move.elapsed_s, 3.15, 1e-12);
  // A wall in the way stops the robot before the cylinder reaches it.
  Robot towards_wall(0.2, Pose2D{0, 0, 3.14159265358979323846});
  const Robot::Move wall = towards_wall.drive(room, 2.95, 0.0, 2.95);
  EXPECT_TRUE(wall.touched);
  EXPECT_NEAR(wall.driven_m, 2.9, 1e-12);
  EXPECT_NEAR(wall.elapsed_s, 2.9, 1e-12);
}

TEST(DynamicObstacles, SweptClearanceFollowsTheMovingCylinder) {
  // Passing by at 0.5 m between centres at t = 2: gap 0.5 - 0.25 - 0.1.
  Room room;
  room.addObstacle(
      std::make_shared<Cylinder>(Eigen::Vector2d(-2, 0.5), 0.25, Eigen::Vector2d(1, 0)));
  const Robot robot(0.2);
  EXPECT_NEAR(robot.sweptClearanceM(room, {0, 0}, {0, 0}, 0.0, 4.0), 0.15, 1e-12);
  EXPECT_NEAR(robot.sweptClearanceM(room, {0, 0}, {0, 0}, 0.0, 1.0), std::hypot(1.0, 0.5) - 0.35,
              1e-12);
}

TEST(DynamicObstacles, NavigatorEndsInACollisionWithAFasterObstacle) {
  // A cylinder five times as fast as the robot comes from behind: it catches up.
  Room room = walledRoom(10.0);
  room.setGoal(Eigen::Vector2d(4, 0));
  room.addObstacle(
      std::make_shared<Cylinder>(Eigen::Vector2d(-2, 0), 0.3, Eigen::Vector2d(0.5, 0)));
  Navigator nav(room, Parameters{});
  EXPECT_EQ(nav.run(), NavigationStatus::kCollision);
  EXPECT_NEAR(nav.minClearanceM(), 0.0, 1e-12);  // it ends touching
  EXPECT_LT(nav.frames().size(), 10u);
}

TEST(DynamicObstacles, AnAbsurdlyFastCylinderEndsItsDriveInsteadOfHanging) {
  // vx = 1e17 m/s: its bounce index is past 2^53, where a `k += 1.0` loop never advanced and
  // the drive hung. The room file refuses such speeds; a room built in code still ends.
  Room room = walledRoom(4.0);
  room.addObstacle(
      std::make_shared<Cylinder>(Eigen::Vector2d(1, 1), 0.2, Eigen::Vector2d(1e17, 0)));
  const Robot robot(0.2);
  const double gap = robot.sweptClearanceM(room, {-1, -1}, {-1, -0.9}, 0.0, 1.0);
  EXPECT_FALSE(std::isnan(gap));
  Parameters p;
  p.max_steps = 3;
  Navigator nav(room, p);
  nav.run();
  EXPECT_LE(nav.frames().size(), 3u);
}

TEST(DynamicObstacles, RunsAreDeterministic) {
  const Room room = readRoomFile(APFM_SAMPLES_DIR "/rooms/dynamic_crossing.json");
  ASSERT_TRUE(room.hasMovingObstacles());
  auto record = [&] {
    Navigator nav(room, Parameters{});
    nav.run();
    apfm::Run run;
    run.frames = nav.frames();
    return std::string(statusName(nav.status())) + runToJson(run).dump();
  };
  EXPECT_EQ(record(), record());
}

TEST(DynamicObstacles, RoomFilesReadAndWriteVelocities) {
  const std::string text = R"({"room": {"width": 4, "height": 4},
    "start": {"x": -1.5, "y": 0, "yaw_deg": 0},
    "obstacles": [{"type": "cylinder", "x": 0, "y": 1, "radius": 0.25, "vx": 0.5, "vy": -0.25},
                  {"type": "cylinder", "x": 1, "y": -1, "radius": 0.25, "vy": 0.2},
                  {"type": "cylinder", "x": 1, "y": 1, "radius": 0.25}]})";
  const Room room = roomFromJson(parseJsonText(text, "r.json"), JsonPath("r.json"));
  EXPECT_EQ(cylinderAt(room, 0).velocityMps(), Eigen::Vector2d(0.5, -0.25));
  EXPECT_EQ(cylinderAt(room, 1).velocityMps(), Eigen::Vector2d(0, 0.2));
  EXPECT_EQ(room.movingCylinders().size(), 2u);
  const nlohmann::json back = roomToJson(room);
  EXPECT_EQ(back["obstacles"][0]["vy"], -0.25);
  EXPECT_FALSE(back["obstacles"][1].contains("vx"));  // zero is not written
  EXPECT_FALSE(back["obstacles"][2].contains("vx"));
  EXPECT_EQ(roomToJson(roomFromJson(back, JsonPath("again"))), back);

  auto errorOf = [](const std::string& doc) {
    try {
      roomFromJson(parseJsonText(doc, "r.json"), JsonPath("r.json"));
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // Velocities belong to cylinders only.
  EXPECT_NE(errorOf(R"({"obstacles": [{"type": "box", "x": 1, "y": 1, "width": 1, "height": 1,
                                        "vx": 1}]})")
                .find("vx"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radius": 1,
                                        "vx": "fast"}]})")
                .find("obstacles[0].vx"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"room": {"width": 4, "height": 4}, "obstacles": [
                         {"type": "cylinder", "x": 1.9, "y": 0, "radius": 0.2, "vx": 1}]})")
                .find("inside the room's walls"),
            std::string::npos);
}

}  // namespace
}  // namespace apfm::sim
