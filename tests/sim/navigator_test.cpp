#include "apfm/sim/navigator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "apfm/angles.h"
#include "apfm/forces_file.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/robot.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/segment.h"

namespace apfm::sim {
namespace {

Room openRoom(std::optional<Eigen::Vector2d> goal) {
  Room room;
  room.setWalls(RoomWalls{10.0, 10.0});
  room.setGoal(goal);
  return room;
}

TEST(Robot, StopsTouchingAWall) {
  Room room;
  room.addObstacle(std::make_shared<Segment>(Eigen::Vector2d(0.5, -1), Eigen::Vector2d(0.5, 1)));
  Robot robot(0.2, Pose2D{0.0, 0.0, 0.0});
  const Robot::Move move = robot.drive(room, 1.0);
  EXPECT_TRUE(move.touched);
  EXPECT_NEAR(move.driven_m, 0.4, 1e-12);
  EXPECT_NEAR(robot.pose().x_m, 0.4, 1e-12);
  EXPECT_NEAR(robot.clearanceM(room), 0.0, 1e-12);
  // Driving along the wall, clear of it, touches nothing.
  Robot beside(0.2, Pose2D{0.35, -3.0, kPi / 2});
  EXPECT_FALSE(beside.drive(room, 6.0).touched);
  EXPECT_NEAR(beside.sweptClearanceM(room, {0.35, -3.0}, {0.35, 3.0}), 0.05, 1e-12);
}

TEST(Navigator, ReachesAGoalPoint) {
  Navigator nav(openRoom(Eigen::Vector2d(1.0, 1.0)), Parameters{});
  EXPECT_EQ(nav.run(), NavigationStatus::kReached);
  // Straight at the goal, 0.1 m a step: reached once within 0.2 m.
  const double d = std::sqrt(2.0);
  const auto steps = static_cast<std::size_t>(std::ceil((d - 0.2) / 0.1 - 1e-9)) + 1;
  EXPECT_EQ(nav.frames().size(), steps);
  EXPECT_NEAR(nav.pathLengthM(), 0.1 * static_cast<double>(steps - 1), 1e-9);
  EXPECT_LE((Eigen::Vector2d(1, 1) - Eigen::Vector2d(nav.pose().x_m, nav.pose().y_m)).norm(), 0.2);
  EXPECT_FALSE(nav.step());  // an ended run stays ended
  EXPECT_EQ(nav.frames().size(), steps);
}

TEST(Navigator, ReachesTheWallAlongTheHeading) {
  Room room = openRoom(std::nullopt);
  room.setStart(Pose2D{0.0, 0.0, kPi / 2});
  Navigator nav(room, Parameters{});
  // No goal point: the paper's rule ended it, and the status says so.
  EXPECT_EQ(nav.run(), NavigationStatus::kReachedWallAhead);
  EXPECT_EQ(statusName(nav.status()), "reached_wall_ahead");
  // The wall is at y = 5; the beam ahead reads below 1 m from y > 4.
  EXPECT_GT(nav.pose().y_m, 4.0);
  EXPECT_LT(nav.pose().y_m, 4.1 + 1e-9);
  const Frame& last = nav.frames().back();
  ASSERT_TRUE(last.time_s && last.pose_world && last.safe_angle_deg && last.scan);
  EXPECT_NEAR(*last.time_s, static_cast<double>(nav.frames().size() - 1), 1e-12);
  EXPECT_NEAR(last.pose_world->yaw_rad, kPi / 2, 1e-15);
}

TEST(Navigator, CollisionStopsWhereItTouched) {
  // With a tiny threshold the method sees nothing and drives into the post.
  Room room = openRoom(Eigen::Vector2d(3.0, 0.0));
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(1.0, 0.0), 0.25));
  Parameters p;
  p.threshold = 0.01;
  Navigator nav(room, p);
  EXPECT_EQ(nav.run(), NavigationStatus::kCollision);
  EXPECT_NEAR(nav.pose().x_m, 1.0 - 0.25 - 0.1, 1e-12);
  EXPECT_NEAR(nav.pathLengthM(), 0.65, 1e-12);
  EXPECT_EQ(nav.minClearanceM(), 0.0);
  EXPECT_EQ(nav.frames().size(), 7u);  // scans at x = 0, 0.1, ..., 0.6; the 7th drive touches
}

TEST(Navigator, StuckFromThe21stScan) {
  Parameters p;
  p.speed = 0.001;  // 0.02 m in 20 steps: less than 0.05 m of progress
  Navigator nav(openRoom(Eigen::Vector2d(3.0, 0.0)), p);
  EXPECT_EQ(nav.run(), NavigationStatus::kStuck);
  EXPECT_EQ(nav.frames().size(), 21u);
  EXPECT_EQ(statusName(nav.status()), "stuck");
}

TEST(Navigator, MaxStepsIsTheLastAllowedScan) {
  Parameters p;
  p.max_steps = 5;
  Navigator nav(openRoom(Eigen::Vector2d(4.0, 0.0)), p);
  EXPECT_EQ(nav.run(), NavigationStatus::kMaxSteps);
  EXPECT_EQ(nav.frames().size(), 5u);
  EXPECT_NEAR(nav.pose().x_m, 0.4, 1e-12);  // the last scan's pose: no drive after it
}

TEST(Navigator, UTrapSampleEndsStuck) {
  Navigator nav(readRoomFile(APFM_SAMPLES_DIR "/rooms/u_trap.json"), Parameters{});
  EXPECT_EQ(nav.run(), NavigationStatus::kStuck);
  EXPECT_GT(nav.minClearanceM(), 0.0);
}

TEST(Navigator, StepByStepIsTheSameRunAndDeterministic) {
  const Room room = readRoomFile(APFM_SAMPLES_DIR "/rooms/cluttered.json");
  Parameters p;
  p.lidar_noise_sigma = 0.005;
  p.lidar_dropout = 0.02;
  p.seed = 7;
  Navigator a(room, p);
  a.run();
  Navigator b(room, p);
  while (b.step()) {
  }
  ASSERT_EQ(a.frames().size(), b.frames().size());
  apfm::Run ra, rb;
  ra.frames = a.frames();
  rb.frames = b.frames();
  EXPECT_EQ(runToJson(ra).dump(), runToJson(rb).dump());
  EXPECT_EQ(a.pose(), b.pose());
  EXPECT_EQ(a.path().size(),
            a.frames().size() + (a.status() == NavigationStatus::kCollision ? 1 : 0));
}

TEST(NavigationStatus, NamesRoundTrip) {
  for (auto s :
       {NavigationStatus::kRunning, NavigationStatus::kReached, NavigationStatus::kReachedWallAhead,
        NavigationStatus::kCollision, NavigationStatus::kStuck, NavigationStatus::kMaxSteps}) {
    EXPECT_EQ(statusFromName(statusName(s)), s);
  }
  EXPECT_FALSE(statusFromName("lost").has_value());
  EXPECT_EQ(statusLabel("reached_wall_ahead"), "reached (wall ahead)");
  EXPECT_EQ(statusLabel("reached"), "reached");
  EXPECT_EQ(statusLabel("newer_word"), "newer_word");
  EXPECT_TRUE(isReachedStatus("reached_wall_ahead"));
  EXPECT_FALSE(isReachedStatus("stuck"));
}

// A streamed run keeps one frame: the same run, the same frames as they come, the same end.
TEST(Navigator, KeepingTheNewestFrameOnlyRunsTheSameRun) {
  const Room room = readRoomFile(APFM_SAMPLES_DIR "/rooms/u_trap.json");
  Navigator all(room, Parameters{});
  Navigator newest(room, Parameters{});
  newest.keepNewestFrameOnly();
  while (true) {
    const bool more = all.step();
    EXPECT_EQ(newest.step(), more);
    ASSERT_EQ(newest.frames().size(), 1u);
    EXPECT_EQ(frameToJson(newest.frames().back()), frameToJson(all.frames().back()));
    if (!more) break;
  }
  EXPECT_EQ(newest.frameCount(), all.frames().size());
  EXPECT_EQ(all.frameCount(), all.frames().size());
  EXPECT_EQ(newest.status(), all.status());
  EXPECT_EQ(newest.pose(), all.pose());
}

}  // namespace
}  // namespace apfm::sim
