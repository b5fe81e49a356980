// apfm resolve and the plotter's what-if with a method without fields: each recorded frame is
// decided again from its pose, scan and recorded motion (recordedRequest). A run re-decided by
// its own method with its own parameters must answer exactly what the loop answered.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../core/temp_files.h"
#include "apfm/error.h"
#include "apfm/method_registry.h"
#include "apfm/run_resolver.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/room_file.h"

namespace apfm::sim {
namespace {

using testing::HasSubstr;

Room clutteredRoom() {
  Room room;
  room.setWalls(RoomWalls{10.0, 6.0});
  room.setStart(Pose2D{-4.0, 0.2, 0.0});
  room.setGoal(Eigen::Vector2d(4.0, -0.3));
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(-1.5, 0.1), 0.4));
  room.addObstacle(std::make_shared<Cylinder>(Eigen::Vector2d(1.0, -0.6), 0.5));
  return room;
}

// The run a navigator drove, as a recording holds it (its room and parameters in the meta).
apfm::Run simulated(const Parameters& params) {
  Navigator nav(clutteredRoom(), params);
  nav.run();
  apfm::Run run;
  run.meta = RecordingMeta{};
  run.meta->parameters = params;
  run.meta->room = roomToJson(clutteredRoom());
  run.frames = nav.frames();
  return run;
}

std::string wordOf(const Method& m) {
  if (std::string_view(m.name) != "exec") return m.name;
  return "exec:/usr/bin/python3 " + std::string(APFM_SAMPLES_DIR) + "/planners/open_space.py";
}

TEST(RedecideTest, EveryMethodReDecidesItsOwnRunExactly) {
  for (const Method& m : methods()) {
    if (m.fields) continue;  // re-solved, not re-decided: run_resolver_test
    SCOPED_TRACE(m.name);
    Parameters p;
    applyMethodWord(wordOf(m), p);
    p.max_steps = 40;
    const apfm::Run recorded = simulated(p);
    ASSERT_GE(recorded.frames.size(), 10u);
    const apfm::Run again = resolveRun(recorded, p, "run");
    ASSERT_EQ(again.frames.size(), recorded.frames.size());
    EXPECT_TRUE(changedSafeDirections(recorded, again).empty());
    for (std::size_t i = 0; i < recorded.frames.size(); ++i) {
      const Frame& a = recorded.frames[i];
      const Frame& b = again.frames[i];
      EXPECT_EQ(a.safe_angle_deg, b.safe_angle_deg) << i;
      EXPECT_EQ(a.command_v_mps, b.command_v_mps) << i;
      EXPECT_EQ(a.command_w_rad_s, b.command_w_rad_s) << i;
      EXPECT_EQ(a.debug, b.debug) << i;
      EXPECT_EQ(a.pose_world, b.pose_world) << i;
      EXPECT_EQ(a.time_s, b.time_s) << i;
    }
  }
}

TEST(RedecideTest, AnotherMethodDecidesTheSameScansOtherwise) {
  Parameters laplace;
  laplace.max_steps = 40;
  const apfm::Run recorded = simulated(laplace);
  Parameters dwa = laplace;
  applyMethodWord("dwa", dwa);
  const apfm::Run decided = resolveRun(recorded, dwa, "run");
  ASSERT_EQ(decided.frames.size(), recorded.frames.size());
  // Every frame a velocity command now, within the robot's limits, and none a safe direction.
  for (const Frame& f : decided.frames) {
    ASSERT_TRUE(f.command_v_mps && f.command_w_rad_s);
    EXPECT_FALSE(f.safe_angle_deg);
    EXPECT_LE(std::abs(*f.command_v_mps), dwa.robot.max_speed_mps);
    EXPECT_LE(std::abs(*f.command_w_rad_s), dwa.robot.max_turn_rate_rad_s);
    EXPECT_TRUE(f.total.empty());
  }
  EXPECT_EQ(changedSafeDirections(recorded, decided).size(), recorded.frames.size());
  EXPECT_EQ(decided.meta->parameters, dwa);
}

TEST(RedecideTest, TheRequestsMotionIsTheRecordedOne) {
  Parameters dwa;
  applyMethodWord("dwa", dwa);
  dwa.max_steps = 10;
  const apfm::Run recorded = simulated(dwa);
  // At rest at the start; then the previous frame's applied command.
  const PlannerRequest first = recordedRequest(recorded, 0, recorded.frames[0], dwa);
  EXPECT_EQ(first.v_mps, 0.0);
  EXPECT_EQ(first.w_rad_s, 0.0);
  EXPECT_EQ(first.goal_world, Eigen::Vector2d(4.0, -0.3));
  const PlannerRequest third = recordedRequest(recorded, 3, recorded.frames[3], dwa);
  EXPECT_EQ(third.v_mps, *recorded.frames[2].command_v_mps);
  EXPECT_EQ(third.w_rad_s, *recorded.frames[2].command_w_rad_s);
  EXPECT_EQ(third.step, 3u);

  // After a heading, the run's speed and no turn; a bag (poses, times, nothing decided) gives
  // the odometry's motion between the frames.
  Parameters laplace;
  laplace.speed = 0.3;
  laplace.max_steps = 5;
  const apfm::Run headed = simulated(laplace);
  const PlannerRequest after = recordedRequest(headed, 2, headed.frames[2], dwa);
  EXPECT_EQ(after.v_mps, 0.3);
  EXPECT_EQ(after.w_rad_s, 0.0);
  apfm::Run bag;
  for (int i = 0; i < 2; ++i) {
    Frame f;
    f.scan = recorded.frames[0].scan;
    f.time_s = 0.5 * i;
    f.pose_world = Pose2D{1.0 + 0.2 * i, 2.0, 0.1 * i};
    bag.frames.push_back(f);
  }
  const PlannerRequest odom = recordedRequest(bag, 1, bag.frames[1], dwa);
  EXPECT_NEAR(odom.v_mps, 0.4, 1e-12);  // 0.2 m along the heading 0 in 0.5 s
  EXPECT_NEAR(odom.w_rad_s, 0.2, 1e-12);
  EXPECT_FALSE(odom.goal_world);
  EXPECT_EQ(odom.goal_rad, 0.0);  // no goal point: the robot frame's goal_deg
}

TEST(RedecideTest, AFailingPlannerFailsTheResolveNamingTheFrame) {
  test::TempDir dir;
  Parameters laplace;
  laplace.max_steps = 6;
  const apfm::Run recorded = simulated(laplace);
  Parameters exec;
  applyMethodWord(
      "exec:/usr/bin/python3 " + dir.write("p.py",
                                           "import sys\nfor i, line in enumerate(sys.stdin):\n"
                                           "    print('junk' if i == 2 else '{\"v\": 0, \"w\": 0}',"
                                           " flush=True)\n"),
      exec);
  try {
    resolveRun(recorded, exec, "run");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("frame 2: "));
  }
  // One frame alone cannot ask an exec planner (one process a run); the others can.
  EXPECT_THROW(resolveRunFrame(recorded, 1, exec), Error);
  Parameters ftg;
  applyMethodWord("ftg", ftg);
  EXPECT_TRUE(resolveRunFrame(recorded, 1, ftg).safe_angle_deg);
}

}  // namespace
}  // namespace apfm::sim
