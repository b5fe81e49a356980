// The Jackal's footprint (0.42 x 0.33 m, corners (+-0.21, +-0.165)) against each kind of shape,
// driving and turning in place, with the contacts worked out by hand. Polylines (a mesh's cut)
// are no convex outline: open chains are thin walls, closed paths bound a solid by even-odd.
#include "apfm/sim/footprint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "apfm/robot_model.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/polyline.h"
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

/// A rectangle's corners, counter-clockwise.
std::vector<Eigen::Vector2d> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

/// A wall around a room: the outer and inner rectangles as two closed paths (even-odd: the
/// wall between them is solid, the room inside is free).
Polyline walledRoom(double inner_x, double inner_y, double outer_x, double outer_y) {
  return Polyline({{rect(-outer_x, -outer_y, outer_x, outer_y), true},
                   {rect(-inner_x, -inner_y, inner_x, inner_y), true}});
}

TEST(JackalFootprint, DrivesIntoAnOpenChainOnlyWhereItHasPieces) {
  // A U open towards the robot, 1 m wide: the robot drives into it until its front side
  // (x = 0.21) meets the back wall x = 1.5, after 1.29 m. Its points as one convex outline
  // would close the U at x = 0.6 and stop it after 0.39 m.
  const Polyline u({{{{0.6, 0.5}, {1.5, 0.5}, {1.5, -0.5}, {0.6, -0.5}}, false}});
  EXPECT_NEAR(*jackal().driveContact(u, Pose2D{}, kAhead), 1.29, 1e-12);
  // The nearest of it: the arms' ends (0.6, +-0.5), from the front corners (0.21, +-0.165).
  EXPECT_NEAR(jackal().gapM(u, Pose2D{}), std::hypot(0.39, 0.335), 1e-12);
  // Drawn in along +y from below, the robot (turned to face +y, 0.42 m along y) meets the end
  // (0.6, -0.5) of the lower arm with its front side y = 0.21 when at y = -0.71: 0.29 m from
  // y = -1.0; at x = 1.05 it is between the arms and meets the lower arm's piece at y = -0.5.
  const Pose2D below{0.6, -1.0, kPi / 2};
  EXPECT_NEAR(*jackal().driveContact(u, below, {0.0, 1.0}), 0.29, 1e-12);
  const Pose2D beside{1.05, -1.0, kPi / 2};
  EXPECT_NEAR(*jackal().driveContact(u, beside, {0.0, 1.0}), 0.29, 1e-12);
  // Beside the U's open end (x = 0.3, so its front corners are at x = 0.465 < 0.6) the way up
  // is free.
  EXPECT_FALSE(jackal().driveContact(u, Pose2D{0.3, -1.0, kPi / 2}, {0.0, 1.0}));
}

TEST(JackalFootprint, InsideAWalledRoomTheWallsAreWhereTheRoomEnds) {
  // Inner room x in [-1, 1], y in [-0.2, 0.2]; wall out to x = +-1.5, y = +-1.
  const Polyline room = walledRoom(1.0, 0.2, 1.5, 1.0);
  EXPECT_FALSE(jackal().touches(room, Pose2D{}));
  EXPECT_NEAR(jackal().gapM(room, Pose2D{}), 0.2 - 0.165, 1e-12);
  // Ahead: the front side reaches the inner wall x = 1 after 0.79 m; behind, the same.
  EXPECT_NEAR(*jackal().driveContact(room, Pose2D{}, kAhead), 0.79, 1e-12);
  EXPECT_NEAR(*jackal().driveContact(room, Pose2D{}, -kAhead), 0.79, 1e-12);
  // Turning left, the front-left corner (0.267068 m out at atan2(0.165, 0.21)) reaches y = 0.2
  // at asin(0.2 / 0.267068); the back-right one reaches y = -0.2 at the same angle.
  const double reach = std::hypot(0.21, 0.165);
  const double expected = std::asin(0.2 / reach) - std::atan2(0.165, 0.21);
  EXPECT_NEAR(*jackal().turnContact(room, Pose2D{}, kPi / 2), expected, 1e-12);
  EXPECT_NEAR(*jackal().turnContact(room, Pose2D{}, -kPi / 2), expected, 1e-12);
  EXPECT_FALSE(jackal().turnContact(room, Pose2D{}, expected * 0.99));
  // In a room wider than the corners' reach, every turn is free.
  EXPECT_FALSE(jackal().turnContact(walledRoom(0.5, 0.5, 1.0, 1.0), Pose2D{}, 2.0 * kPi));
}

TEST(JackalFootprint, AFootprintInsideTheSolidOfAPolylineTouchesIt) {
  // At (0, 0.6) the footprint (y in [0.435, 0.765]) lies wholly inside the wall between
  // y = 0.2 and y = 1, crossing no piece: even-odd makes that solid, so it is a contact.
  const Polyline room = walledRoom(1.0, 0.2, 1.5, 1.0);
  const Pose2D in_wall{0.0, 0.6, 0.0};
  EXPECT_TRUE(jackal().touches(room, in_wall));
  EXPECT_EQ(jackal().gapM(room, in_wall), 0.0);
  EXPECT_EQ(*jackal().driveContact(room, in_wall, kAhead), 0.0);
  EXPECT_EQ(*jackal().turnContact(room, in_wall, 0.1), 0.0);
  // Outside the wall (x = 2, so its back side is at 1.79) it is 0.29 m clear of the outer loop.
  EXPECT_NEAR(jackal().gapM(room, Pose2D{2.0, 0.0, 0.0}), 0.29, 1e-12);
  EXPECT_NEAR(*jackal().driveContact(room, Pose2D{2.0, 0.0, 0.0}, -kAhead), 0.29, 1e-12);
}

TEST(JackalFootprint, ASweepOverAShortPieceTouchesIt) {
  // A 0.1 m piece across the way at x = 0.8, between the paths of the corners (y = +-0.165):
  // driving from 0 to 1.5 the front side sweeps over it, though neither end place touches it
  // and no corner's path comes nearer than 0.115 m.
  const Eigen::Vector2d a(0.8, -0.05), b(0.8, 0.05);
  EXPECT_EQ(jackal().sweptGapM(Segment(a, b), Pose2D{}, {1.5, 0.0}), 0.0);
  EXPECT_EQ(jackal().sweptGapM(Polyline({{{a, b}, false}}), Pose2D{}, {1.5, 0.0}), 0.0);
  // Short of it (to 0.5: the front side at 0.71), the gap is 0.09.
  EXPECT_NEAR(jackal().sweptGapM(Polyline({{{a, b}, false}}), Pose2D{}, {0.5, 0.0}), 0.09, 1e-12);
}

}  // namespace
}  // namespace apfm::sim
