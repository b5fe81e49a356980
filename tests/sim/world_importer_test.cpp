#include "apfm/sim/world_importer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "apfm/angles.h"
#include "apfm/json_file.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/room_file.h"
#include "temp_files.h"

namespace apfm::sim {
namespace {

using test::errorOf;

const std::string kData = APFM_SIM_TEST_DATA;

TEST(WorldImporter, StatePosesAndScalesWin) {
  const ImportedWorld w = importWorld(kData + "/state_world.sdf", Parameters{});
  EXPECT_TRUE(w.warnings.empty());
  EXPECT_FALSE(w.room.walls().has_value());
  // The robot's state pose, not its model pose (5, 5).
  EXPECT_NEAR(w.room.start().x_m, 0.5, 1e-12);
  EXPECT_NEAR(w.room.start().y_m, -0.25, 1e-12);
  EXPECT_NEAR(w.room.start().yaw_rad, kPi / 2, 1e-12);
  ASSERT_EQ(w.room.obstacles().size(), 3u);  // the robot is no obstacle
  const auto* crate = dynamic_cast<const Box*>(w.room.obstacles()[0].get());
  ASSERT_NE(crate, nullptr);
  EXPECT_NEAR(crate->center().x(), 2.0, 1e-12);
  EXPECT_NEAR(crate->center().y(), 1.0, 1e-12);
  EXPECT_NEAR(crate->widthM(), 0.5, 1e-12);   // 1 m scaled by 0.5
  EXPECT_NEAR(crate->heightM(), 0.5, 1e-12);  // 2 m scaled by 0.25
  EXPECT_NEAR(crate->yawRad(), kPi / 4, 1e-12);
  const auto* drum = dynamic_cast<const Cylinder*>(w.room.obstacles()[1].get());
  ASSERT_NE(drum, nullptr);
  EXPECT_NEAR(drum->center().x(), -2.0, 1e-12);
  EXPECT_NEAR(drum->radiusM(), 0.3, 1e-12);
  // A model without a state keeps its own pose.
  const auto* unmoved = dynamic_cast<const Box*>(w.room.obstacles()[2].get());
  ASSERT_NE(unmoved, nullptr);
  EXPECT_NEAR(unmoved->center().x(), -1.0, 1e-12);
  EXPECT_NEAR(unmoved->yawRad(), 0.5, 1e-12);
}

TEST(WorldImporter, SpheresHeightsMeshesAndRobots) {
  const ImportedWorld w = importWorld(kData + "/corners_world.sdf", Parameters{});
  // The statue's mesh is read now; it stands wholly above the LiDAR's plane, so adds nothing.
  ASSERT_EQ(w.warnings.size(), 1u);
  EXPECT_NE(w.warnings[0].find("model 'ground_plane': plane"), std::string::npos);
  // The default robot is the waffle; my_robot is then an obstacle. The shelf above the plane and
  // the curb below it are not.
  EXPECT_EQ(w.room.start(), (Pose2D{-3.0, -3.0, 0.0}));
  ASSERT_EQ(w.room.obstacles().size(), 4u);
  const auto* ball = dynamic_cast<const Cylinder*>(w.room.obstacles()[0].get());
  ASSERT_NE(ball, nullptr);
  EXPECT_NEAR(ball->radiusM(), std::sqrt(0.05 * 0.05 - 0.03 * 0.03), 1e-12);
  const auto* big = dynamic_cast<const Cylinder*>(w.room.obstacles()[1].get());
  ASSERT_NE(big, nullptr);
  EXPECT_NEAR(big->radiusM(), std::sqrt(0.25 - 0.33 * 0.33), 1e-12);
  const auto* post = dynamic_cast<const Cylinder*>(w.room.obstacles()[2].get());
  ASSERT_NE(post, nullptr);  // link pose and collision pose both count
  EXPECT_NEAR(post->center().x(), 2.5, 1e-12);
  EXPECT_NEAR(post->center().y(), -1.0, 1e-12);

  Parameters high;
  high.lidar_height = 1.0;  // the shelf and the post reach it; balls and my_robot do not
  EXPECT_EQ(importWorld(kData + "/corners_world.sdf", high).room.obstacles().size(), 2u);

  const ImportedWorld named = importWorld(kData + "/corners_world.sdf", Parameters{}, "my_robot");
  EXPECT_NEAR(named.room.start().x_m, 0.5, 1e-12);
  EXPECT_NEAR(named.room.start().yaw_rad, kPi, 1e-12);
  EXPECT_EQ(named.room.obstacles().size(), 3u);
}

TEST(WorldImporter, ClearErrors) {
  EXPECT_EQ(errorOf([] { importWorld(kData + "/corners_world.sdf", Parameters{}, "nobody"); }),
            kData + "/corners_world.sdf: no model named 'nobody' to use as the robot");
  EXPECT_EQ(errorOf([] { importWorld(kData + "/broken_world.sdf", Parameters{}); }),
            kData + "/broken_world.sdf: not an SDF world (broken XML?)");
  EXPECT_EQ(errorOf([] { importWorld(kData + "/missing.sdf", Parameters{}); }),
            kData + "/missing.sdf: no such file");
  test::TempDir dir;
  const std::string no_world = dir.write("model.sdf", R"(<?xml version="1.0"?>
<sdf version="1.7"><model name="m"><link name="l"/></model></sdf>)");
  EXPECT_EQ(errorOf([&] { importWorld(no_world, Parameters{}); }),
            no_world + ": no <world> in the file");
}

TEST(WorldImporter, PaperWorldIsTheSampleRoom) {
  const ImportedWorld w =
      importWorld(APFM_SAMPLES_DIR "/worlds/obstacle_avoidance.sdf", Parameters{});
  // 4 walls, 7 boxes, 8 cylinders; the robot at the origin (state pose) facing +x.
  EXPECT_EQ(w.room.obstacles().size(), 19u);
  EXPECT_NEAR(w.room.start().x_m, 6.7e-05, 1e-12);
  EXPECT_NEAR(w.room.start().yaw_rad, 8e-06, 1e-9);
  EXPECT_EQ(roomToJson(w.room), readJsonFile(APFM_SAMPLES_DIR "/rooms/paper_room.json"));
}

}  // namespace
}  // namespace apfm::sim
