#include "apfm/sim/lidar.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "apfm/angles.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"

namespace apfm::sim {
namespace {

Room squareRoom(double side_m) {
  Room room;
  room.setWalls(RoomWalls{side_m, side_m});
  return room;
}

TEST(Lidar, DefaultIsThePapersSensor) {
  Lidar lidar{Parameters{}};
  const Scan scan = lidar.scan(squareRoom(4.0), Pose2D{});
  ASSERT_EQ(scan.size(), 360u);
  EXPECT_NEAR(scan.angle_min_rad, degToRad(-179.0), 1e-15);
  EXPECT_NEAR(scan.increment_rad, degToRad(1.0), 1e-15);
  EXPECT_EQ(scan.range_max_m, 6.0);
  EXPECT_TRUE(scan.coversFullCircle());
}

TEST(Lidar, WallsOfASquareRoomExactly) {
  // From (x0, y0) facing yaw, each beam meets one of the four walls at half-side 2: the nearest
  // of the two walls the beam points at.
  const Pose2D pose{0.3, -0.7, degToRad(20.0)};
  Lidar lidar{Parameters{}};
  const Scan scan = lidar.scan(squareRoom(4.0), pose);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double a = pose.yaw_rad + scan.angleRad(i);
    const double dx = std::cos(a), dy = std::sin(a);
    double expected = INFINITY;
    if (dx > 0) expected = std::min(expected, (2.0 - pose.x_m) / dx);
    if (dx < 0) expected = std::min(expected, (-2.0 - pose.x_m) / dx);
    if (dy > 0) expected = std::min(expected, (2.0 - pose.y_m) / dy);
    if (dy < 0) expected = std::min(expected, (-2.0 - pose.y_m) / dy);
    EXPECT_NEAR(scan.ranges_m[i], expected, 1e-9) << "beam " << i;
  }
}

TEST(Lidar, CylinderAndRotatedBoxInAnyBeamLayout) {
  Room room;
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(2.0, 0.0), 0.5));
  room.addObstacle(std::make_shared<Box>(Eigen::Vector2d(0.0, 3.0), 1.0, 1.0, degToRad(45.0)));
  Parameters p;
  p.lidar_angle_min_deg = 90.0;
  p.lidar_increment_deg = -0.5;  // a negative increment, starting at the box
  p.lidar_beams = 181;
  p.range_max = 10.0;
  Lidar lidar(p);
  const Scan scan = lidar.scan(room, Pose2D{});
  ASSERT_EQ(scan.size(), 181u);
  EXPECT_NEAR(scan.ranges_m[0], 3.0 - std::sqrt(0.5), 1e-9);  // the box's corner
  EXPECT_NEAR(scan.ranges_m[180], 1.5, 1e-9);                 // the cylinder's front
  const double a = degToRad(10.0);                            // beam 160: 10 degrees
  const double b = 2.0 * std::cos(a);
  EXPECT_NEAR(scan.ranges_m[160], b - std::sqrt(b * b - 4.0 + 0.25), 1e-9);
  EXPECT_TRUE(std::isnan(scan.ranges_m[90]));  // 45 degrees: nothing there
}

TEST(Lidar, BeyondRangeIsNoReturn) {
  Parameters p;
  p.range_max = 2.5;
  Lidar lidar(p);
  const Scan scan = lidar.scan(squareRoom(4.0), Pose2D{});
  EXPECT_TRUE(std::isnan(scan.ranges_m[179 + 45]));  // 2.83 m to the corner
  EXPECT_NEAR(scan.ranges_m[179], 2.0, 1e-12);       // straight ahead, within range
  EXPECT_EQ(scan.range_max_m, 2.5);
}

TEST(Lidar, NoiseIsSeededAndOffByDefault) {
  const Room room = squareRoom(4.0);
  Parameters p;
  Lidar exact(p);
  const Scan clean = exact.scan(room, Pose2D{});
  p.lidar_noise_sigma = 0.01;
  p.lidar_dropout = 0.1;
  p.seed = 42;
  Lidar a(p), b(p);
  const Scan na = a.scan(room, Pose2D{});
  const Scan nb = b.scan(room, Pose2D{});
  int dropped = 0;
  double sum_sq = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < na.size(); ++i) {
    EXPECT_TRUE(na.ranges_m[i] == nb.ranges_m[i] ||
                (std::isnan(na.ranges_m[i]) && std::isnan(nb.ranges_m[i])));
    if (std::isnan(na.ranges_m[i])) {
      ++dropped;
    } else {
      sum_sq += std::pow(na.ranges_m[i] - clean.ranges_m[i], 2);
      ++n;
    }
  }
  EXPECT_GT(dropped, 10);
  EXPECT_LT(dropped, 70);
  const double sigma = std::sqrt(sum_sq / n);
  EXPECT_GT(sigma, 0.007);
  EXPECT_LT(sigma, 0.013);
  // The next scan draws new noise; another seed draws other noise.
  EXPECT_NE(a.scan(room, Pose2D{}).ranges_m, na.ranges_m);
  p.seed = 43;
  Lidar c(p);
  EXPECT_NE(c.scan(room, Pose2D{}).ranges_m, na.ranges_m);
}

}  // namespace
}  // namespace apfm::sim
