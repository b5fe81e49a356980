// The Jackal's footprint (0.42 x 0.33 m, corners (+-0.21, +-0.165)) against each kind of shape,
// driving and turning in place, with the contacts worked out by hand.
#include "apfm/sim/footprint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "apfm/robot_model.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/robot.h"
#include "apfm/sim/segment.h"

namespace apfm::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector2d kAhead(1.0, 0.0);

Footprint jackal() { return Footprint(robotModelByName("jackal"), 0.33); }

TEST(JackalFootprint, DrivesIntoACylinderHeadOn) {
  // The front side x = 0.21 meets the cylinder's near point 1.0 - 0.075 after 0.715 m.
  const Cylinder c({1.0, 0.0}, 0.075);
  EXPECT_NEAR(*jackal().driveContact(c, Pose2D{}, kAhead), 0.715, 1e-12);
}

TEST(JackalFootprint, DrivesIntoACylinderWithItsCorner) {
  // Centre 0.035 above the side y = 0.165: the corner (0.21 + t, 0.165) is 0.075 from it when
  // 0.79 - t = sqrt(0.075^2 - 0.035^2) = sqrt(0.0044).
  const Cylinder c({1.0, 0.2}, 0.075);
  EXPECT_NEAR(*jackal().driveContact(c, Pose2D{}, kAhead), 0.79 - std::sqrt(0.0044), 1e-12);
}

TEST(JackalFootprint, PassesACylinderBesideIt) {
  // 0.25 - 0.075 = 0.175 > 0.165: the cylinder passes 1 cm beside the side.
  const Cylinder c({1.0, 0.25}, 0.075);
  EXPECT_FALSE(jackal().driveContact(c, Pose2D{}, kAhead));
  // A disc of the same width (0.33) would pass too; one of the diagonal (0.534 m) would not:
  // the rectangle is what lets the Jackal through.
  EXPECT_FALSE(Cylinder({1.0, 0.25}, 0.075).discContact({0, 0}, kAhead, 0.165));
  EXPECT_TRUE(Cylinder({1.0, 0.25}, 0.075).discContact({0, 0}, kAhead, 0.267));
}

TEST(JackalFootprint, DrivesIntoABoxAndSegments) {
  // A wall box whose face is at x = 0.95: 0.74 m.
  const Box wall({1.0, 0.0}, 0.1, 2.0, 0.0);
  EXPECT_NEAR(*jackal().driveContact(wall, Pose2D{}, kAhead), 0.74, 1e-12);
  // A segment across the way at x = 0.5: 0.29 m; one along the way whose end is at x = 0.5:
  // its end meets the front side, 0.29 m too.
  EXPECT_NEAR(*jackal().driveContact(Segment({0.5, -1.0}, {0.5, 1.0}), Pose2D{}, kAhead), 0.29,
              1e-12);
  EXPECT_NEAR(*jackal().driveContact(Segment({0.5, 0.0}, {0.8, 0.0}), Pose2D{}, kAhead), 0.29,
              1e-12);
  // Turned 90 degrees, the robot drives along +y with its 0.42 m length: the side y = 0.21.
  const Pose2D facing_y{0.0, 0.0, kPi / 2};
  EXPECT_NEAR(*jackal().driveContact(Segment({-1.0, 0.5}, {1.0, 0.5}), facing_y, {0.0, 1.0}), 0.29,
              1e-12);
}

TEST(JackalFootprint, TurnsIntoACylinder) {
  // A cylinder at (0, 0.3): 0.225 - 0.165 = 6 cm above the top side. Turning, its centre (seen
  // from the robot) goes round on a circle of 0.3 until it is 0.075 from the top side, at
  // y = 0.24: (0.18, 0.24), 36.87 degrees (a 3-4-5 triangle) either way.
  const Cylinder c({0.0, 0.3}, 0.075);
  const double expected = std::atan2(0.18, 0.24);
  EXPECT_NEAR(*jackal().turnContact(c, Pose2D{}, kPi / 2), expected, 1e-12);
  EXPECT_NEAR(*jackal().turnContact(c, Pose2D{}, -kPi / 2), expected, 1e-12);
  // Not far enough to touch: a turn of 30 degrees is free.
  EXPECT_FALSE(jackal().turnContact(c, Pose2D{}, kPi / 6));
  // Out of the corners' reach (0.4 - 0.075 > sqrt(0.21^2 + 0.165^2) = 0.267): any turn is free.
  EXPECT_FALSE(jackal().turnContact(Cylinder({0.0, 0.4}, 0.075), Pose2D{}, kPi));
}

TEST(JackalFootprint, TurnsIntoAWallWithACorner) {
  // A wall whose face is y = 0.25: turning left, the corner (0.21, 0.165), 0.267068 m out at
  // atan2(0.165, 0.21), reaches it at asin(0.25 / 0.267068).
  const double reach = std::hypot(0.21, 0.165);
  const double expected = std::asin(0.25 / reach) - std::atan2(0.165, 0.21);
  EXPECT_NEAR(*jackal().turnContact(Box({0.0, 0.3}, 2.0, 0.1, 0.0), Pose2D{}, kPi / 2), expected,
              1e-12);
  EXPECT_NEAR(*jackal().turnContact(Segment({-1.0, 0.25}, {1.0, 0.25}), Pose2D{}, kPi / 2),
              expected, 1e-12);
  // The end (0, 0.2) of a segment standing up, 0.2 m from the centre, is met by the top side
  // (0.165 from the centre) when, seen from the robot, it has turned to (0.2 sin phi, 0.2 cos
  // phi) with 0.2 cos phi = 0.165 (x' = 0.113 <= 0.21); the corner would reach x = 0 only at 51.8
  // degrees.
  EXPECT_NEAR(*jackal().turnContact(Segment({0.0, 0.2}, {0.0, 1.0}), Pose2D{}, kPi / 2),
              std::acos(0.165 / 0.2), 1e-12);
}

TEST(JackalFootprint, RobotStopsWhereTheTurnTouches) {
  Room room;
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(0.0, 0.3), 0.075));
  Robot robot(jackal(), Pose2D{});
  const Robot::Turn turn = robot.turn(room, kPi / 2);
  EXPECT_TRUE(turn.touched);
  EXPECT_NEAR(turn.turned_rad, std::atan2(0.18, 0.24), 1e-12);
  EXPECT_NEAR(robot.pose().yaw_rad, std::atan2(0.18, 0.24), 1e-12);
  EXPECT_NEAR(robot.clearanceM(room), 0.0, 1e-12);
}

TEST(JackalFootprint, PaddingMovesTheSidesOut) {
  RobotModel padded = robotModelByName("jackal");
  padded.padding_m = 0.05;
  const Footprint f(padded, 0.33);
  EXPECT_NEAR(f.cornersM()[2].x(), 0.26, 1e-12);
  EXPECT_NEAR(f.cornersM()[2].y(), 0.215, 1e-12);
  EXPECT_NEAR(*f.driveContact(Cylinder({1.0, 0.0}, 0.075), Pose2D{}, kAhead), 0.665, 1e-12);
}

}  // namespace
}  // namespace apfm::sim
