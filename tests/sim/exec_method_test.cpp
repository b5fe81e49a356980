// The exec protocol through the navigation loop: the requests, both kinds of answers and the
// poses after them, the optional fields and debug values, and failures ending as planner_error.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "../core/temp_files.h"
#include "apfm/angles.h"
#include "apfm/external_planner.h"
#include "apfm/method_registry.h"
#include "apfm/sim/navigator.h"

namespace apfm::sim {
namespace {

using testing::HasSubstr;
using testing::StartsWith;

Room openRoom() {
  Room room;
  room.setWalls(RoomWalls{10.0, 10.0});
  room.setStart(Pose2D{-3.0, 0.0, 0.0});
  room.setGoal(Eigen::Vector2d(4.0, 0.0));
  return room;
}

Parameters execParams(const test::TempDir& dir, const std::string& body) {
  Parameters p;
  applyMethodWord("exec:/usr/bin/python3 " + dir.write("planner.py", "import sys, json\n" + body),
                  p);
  p.max_steps = 3;
  p.planner_timeout = 10.0;
  return p;
}

TEST(ExecMethodTest, RequestsCarryTheStepPoseGoalRobotAndTheFramesScan) {
  test::TempDir dir;
  const std::string log = dir.file("requests.jsonl");
  Navigator nav(openRoom(), execParams(dir, "log = open('" + log + R"(', 'w')
for line in sys.stdin:
    log.write(line); log.flush()
    print('{"safe_angle_deg": 0}', flush=True)
)"));
  nav.run();
  ASSERT_EQ(nav.frames().size(), 3u);
  std::ifstream in(log);
  std::string line;
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(std::getline(in, line));
    const auto r = nlohmann::json::parse(line);
    const Frame& f = nav.frames()[k];
    EXPECT_EQ(r["step"], k);
    EXPECT_DOUBLE_EQ(r["time_s"].get<double>(), *f.time_s);
    EXPECT_DOUBLE_EQ(r["pose"]["x"].get<double>(), f.pose_world->x_m);
    EXPECT_DOUBLE_EQ(r["pose"]["y"].get<double>(), f.pose_world->y_m);
    EXPECT_NEAR(r["pose"]["yaw_deg"].get<double>(), radToDeg(f.pose_world->yaw_rad), 1e-9);
    EXPECT_EQ(r["goal"], (nlohmann::json{{"x", 4.0}, {"y", 0.0}}));
    EXPECT_EQ(r["robot"]["name"], "turtlebot3_burger");
    EXPECT_EQ(r["robot"]["footprint"], "disc");
    const auto& scan = r["scan"];
    EXPECT_DOUBLE_EQ(scan["angle_min_deg"].get<double>(), -179.0);
    EXPECT_DOUBLE_EQ(scan["angle_increment_deg"].get<double>(), 1.0);
    ASSERT_EQ(scan["ranges"].size(), f.scan->size());
    for (std::size_t i = 0; i < f.scan->size(); ++i) {
      const double m = f.scan->ranges_m[i];
      if (std::isfinite(m)) {
        EXPECT_DOUBLE_EQ(scan["ranges"][i].get<double>(), m);
      } else {
        EXPECT_TRUE(scan["ranges"][i].is_null());
      }
    }
  }
  // The first frame is the start pose, not turned to the goal.
  EXPECT_EQ(*nav.frames()[0].pose_world, openRoom().start());
}

TEST(ExecMethodTest, ASafeAngleTurnsDrivesAndTurnsBackAsThePapersLoop) {
  test::TempDir dir;
  Parameters p = execParams(dir, R"(
for line in sys.stdin:
    print('{"safe_angle_deg": 90}', flush=True)
)");
  p.max_steps = 2;
  Navigator nav(openRoom(), p);
  nav.run();
  ASSERT_EQ(nav.frames().size(), 2u);
  EXPECT_EQ(*nav.frames()[0].safe_angle_deg, 90.0);
  const Pose2D& after = *nav.frames()[1].pose_world;
  EXPECT_NEAR(after.x_m, -3.0, 1e-12);
  EXPECT_NEAR(after.y_m, 0.1, 1e-12);  // speed 0.1 m/s * 1 s, straight to the left
  EXPECT_NEAR(after.yaw_rad, std::atan2(-0.1, 7.0), 1e-12);  // back to the goal heading
}

TEST(ExecMethodTest, AVelocityAnswerIsAnExactArcClampedToTheRobotsLimits) {
  test::TempDir dir;
  Parameters p = execParams(dir, R"(
for line in sys.stdin:
    k = json.loads(line)["step"]
    print(json.dumps({"v": 0.1, "w": 0.5} if k == 0 else {"v": 5, "w": -10}), flush=True)
)");
  Navigator nav(openRoom(), p);
  nav.run();
  ASSERT_EQ(nav.frames().size(), 3u);
  const Frame& f0 = nav.frames()[0];
  EXPECT_FALSE(f0.safe_angle_deg);
  EXPECT_EQ(*f0.command_v_mps, 0.1);
  EXPECT_EQ(*f0.command_w_rad_s, 0.5);
  // r = v / w = 0.2 m; after 1 s the heading is 0.5 rad.
  const Pose2D& a = *nav.frames()[1].pose_world;
  EXPECT_NEAR(a.x_m, -3.0 + 0.2 * std::sin(0.5), 1e-12);
  EXPECT_NEAR(a.y_m, 0.2 * (1.0 - std::cos(0.5)), 1e-12);
  EXPECT_NEAR(a.yaw_rad, 0.5, 1e-12);
  // The Burger's limits: 0.22 m/s, 2.84 rad/s; the applied values are the recorded ones.
  EXPECT_EQ(*nav.frames()[1].command_v_mps, 0.22);
  EXPECT_EQ(*nav.frames()[1].command_w_rad_s, -2.84);
}

TEST(ExecMethodTest, FieldsAndDebugValuesAreRecordedInTheFrame) {
  test::TempDir dir;
  Parameters p = execParams(dir, R"(
for line in sys.stdin:
    n = len(json.loads(line)["scan"]["ranges"])
    print(json.dumps({"safe_angle_deg": 0, "fields": {"total": [1.0] * n, "repulsive": [0.5] * n},
                      "debug": {"gap": 1.5, "k": 2}}), flush=True)
)");
  p.max_steps = 1;
  Navigator nav(openRoom(), p);
  nav.run();
  const Frame& f = nav.frames()[0];
  ASSERT_EQ(f.total.size(), 360u);
  EXPECT_EQ(f.total[5].magnitude, 1.0);
  EXPECT_EQ(f.repulsive[5].magnitude, 0.5);
  EXPECT_EQ(f.attractive[5].magnitude, 0.0);
  EXPECT_EQ(f.total[0].angle_deg, -179.0);
  EXPECT_EQ(f.debug, (std::vector<std::pair<std::string, double>>{{"gap", 1.5}, {"k", 2.0}}));
}

struct Failing {
  const char* label;
  const char* after_two;  // what the planner does at the third request
  const char* says;
};

TEST(ExecMethodTest, EveryFailureEndsAsPlannerErrorWithTheFramesBeforeIt) {
  const Failing cases[] = {
      {"exit", "sys.exit(0)", "exited with status 0"},
      {"junk", "print('not json', flush=True)", "not a JSON object"},
      {"shape", "print('{\"v\": 1}', flush=True)", "no \"w\""},
      {"nan", "print('{\"safe_angle_deg\": \"x\"}', flush=True)", "not a finite number"},
      {"timeout", "import time; time.sleep(30)", "no answer within 0.5 s"},
  };
  for (const Failing& c : cases) {
    test::TempDir dir;
    Parameters p = execParams(dir, std::string(R"(
k = 0
for line in sys.stdin:
    if k == 2:
        )") + c.after_two + R"(
    print('{"safe_angle_deg": 0}', flush=True)
    k += 1
)");
    p.max_steps = 10;
    p.planner_timeout = 0.5;
    Navigator nav(openRoom(), p);
    EXPECT_EQ(nav.run(), NavigationStatus::kPlannerError) << c.label;
    EXPECT_EQ(nav.frames().size(), 2u) << c.label;
    EXPECT_THAT(nav.plannerError(), StartsWith("step 2: ")) << c.label;
    EXPECT_THAT(nav.plannerError(), HasSubstr(c.says)) << c.label;
    EXPECT_EQ(nav.plannerError().find('\n'), std::string::npos) << c.label;
  }
}

// A planner inside the program (issue #32's Python callables) through the same interface.
class Spinner final : public ExternalPlanner {
 public:
  nlohmann::json answer(const nlohmann::json& request) override {
    if (request["step"] == 3) throw PlannerError("raised ValueError: enough");
    return {{"v", 0.0}, {"w", 1.0}};
  }
};

TEST(ExecMethodTest, AnExternalPlannerObjectDrivesTheLoopToo) {
  Parameters p;
  p.max_steps = 10;
  Navigator nav(openRoom(), p, std::make_unique<Spinner>());
  EXPECT_EQ(nav.run(), NavigationStatus::kPlannerError);
  EXPECT_EQ(nav.plannerError(), "step 3: raised ValueError: enough");
  ASSERT_EQ(nav.frames().size(), 3u);
  EXPECT_NEAR(nav.frames()[2].pose_world->yaw_rad, 2.0, 1e-12);
  EXPECT_NEAR(nav.frames()[2].pose_world->x_m, -3.0, 1e-12);
}

}  // namespace
}  // namespace apfm::sim
