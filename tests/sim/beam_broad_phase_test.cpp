#include "apfm/sim/beam_broad_phase.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "apfm/angles.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/lidar.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/segment.h"

namespace apfm::sim {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The broad phase only skips shapes a beam cannot hit: every range, to the bit, is what testing
// every shape gives.
void expectSameAsEveryShape(const Room& room, const Parameters& params, const Pose2D& pose) {
  Lidar lidar(params);
  const Scan ours = lidar.scan(room, pose);
  const Scan ref = lidar.scanEveryShape(room, pose);
  ASSERT_EQ(ours.size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ASSERT_TRUE(sameBits(ours.ranges_m[i], ref.ranges_m[i]))
        << "beam " << i << ": " << ours.ranges_m[i] << " vs " << ref.ranges_m[i] << " at ("
        << pose.x_m << ", " << pose.y_m << ", " << pose.yaw_rad << ")";
  }
}

Room clutter(std::mt19937_64& rng, int obstacles, double side_m) {
  std::uniform_real_distribution<double> pos(-side_m / 2, side_m / 2), size(0.02, 0.6),
      yaw(-kPi, kPi);
  Room room;
  room.setWalls(RoomWalls{side_m, side_m});
  for (int i = 0; i < obstacles; ++i) {
    const Eigen::Vector2d c(pos(rng), pos(rng));
    switch (i % 3) {
      case 0:
        room.addObstacle(std::make_shared<Cylinder>(c, size(rng)));
        break;
      case 1:
        room.addObstacle(std::make_shared<Box>(c, size(rng), size(rng), yaw(rng)));
        break;
      default:
        room.addObstacle(std::make_shared<Segment>(c, c + Eigen::Vector2d(size(rng), size(rng))));
    }
  }
  return room;
}

TEST(BeamBroadPhase, SameRangesAsEveryShapeInRandomRooms) {
  // Any pose, inside obstacles too; beam layouts: the paper's, a negative increment, a coarse
  // sweep, one of many turns, a fine partial one, a short range.
  std::mt19937_64 rng(5);
  struct Layout {
    double min_deg, inc_deg;
    int beams;
    double range_m;
  };
  const Layout layouts[] = {{-179, 1, 360, 6},  {90, -0.5, 181, 10},  {0, 37, 10, 6},
                            {-180, 1, 1085, 6}, {-10, 0.01, 2000, 6}, {-179, 1, 360, 0.4}};
  std::uniform_real_distribution<double> pos(-3.5, 3.5), yaw(-kPi, kPi);
  for (const Layout& l : layouts) {
    Parameters p;
    p.lidar_angle_min_deg = l.min_deg;
    p.lidar_increment_deg = l.inc_deg;
    p.lidar_beams = l.beams;
    p.range_max = l.range_m;
    for (int r = 0; r < 6; ++r) {
      const Room room = clutter(rng, 10 + 20 * r, 7.0);
      for (int k = 0; k < 8; ++k)
        expectSameAsEveryShape(room, p, Pose2D{pos(rng), pos(rng), yaw(rng)});
    }
  }
}

TEST(BeamBroadPhase, EdgeCasesOfTheSensorsPlace) {
  Room room;
  room.setWalls(RoomWalls{4.0, 4.0});
  room.addObstacle(std::make_shared<Segment>(Eigen::Vector2d(-1, 1), Eigen::Vector2d(1, 1)));
  room.addObstacle(std::make_shared<Box>(Eigen::Vector2d(1, -1), 1.0, 0.5, degToRad(30)));
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(-1, -1), 0.5));
  const Parameters p;
  for (const Pose2D& pose :
       {Pose2D{0, 1, 0},                  // on a segment
        Pose2D{2, 0, 0},                  // on a wall
        Pose2D{2, 2, 0.3},                // in a corner
        Pose2D{-1, -1, 0},                // at a cylinder's centre
        Pose2D{-1, -0.5, 0},              // on its edge
        Pose2D{1, -1, 1.0},               // in a box
        Pose2D{3, 1, 0},                  // collinear with a segment, outside the walls
        Pose2D{-1.5, 1, kPi / 2 + 1e-3},  // collinear with the segment, beside its end
        Pose2D{0, 0, 0}, Pose2D{0.3, 0.2, degToRad(179.5)}}) {
    expectSameAsEveryShape(room, p, pose);
  }
}

TEST(BeamBroadPhase, SkipsWhatABeamCannotHit) {
  // A cylinder dead ahead at 3 m: only beams near 0 degrees list it; beyond range, none.
  std::vector<std::shared_ptr<const Shape>> shapes = {
      std::make_shared<Cylinder>(Eigen::Vector2d(3, 0), 0.5),
      std::make_shared<Cylinder>(Eigen::Vector2d(-9, 0), 0.5)};
  BeamBroadPhase phase;
  phase.build(shapes, Eigen::Vector2d::Zero(), degToRad(-179), degToRad(1), 360, 6.0);
  std::size_t listed = 0;
  for (std::size_t i = 0; i < 360; ++i) {
    for (const auto s : phase.candidates(i)) {
      EXPECT_EQ(s, 0u);
      EXPECT_LE(std::abs(static_cast<double>(i) - 179.0), 11.0) << i;  // asin(1/6) = 9.6 degrees
      ++listed;
    }
  }
  EXPECT_GE(listed, 19u);
  EXPECT_LE(listed, 23u);
}

TEST(BeamBroadPhase, SampleRoomsAndMovingObstacles) {
  for (const char* name : {"paper_room", "cluttered", "corridor", "u_trap", "dynamic_crossing"}) {
    const Room room = readRoomFile(std::string(APFM_SAMPLES_DIR "/rooms/") + name + ".json");
    for (double t : {0.0, 3.0, 11.5}) {
      const Room now = room.at(t);
      for (const Pose2D& pose : {room.start(), Pose2D{0.1, -0.2, 1.0}, Pose2D{1.0, 0.5, -2.0}}) {
        expectSameAsEveryShape(now, Parameters{}, pose);
      }
    }
  }
}

}  // namespace
}  // namespace apfm::sim
