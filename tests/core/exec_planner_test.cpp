#include "apfm/exec_planner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <cerrno>
#include <limits>

#include "apfm/error.h"
#include "apfm/method_planner.h"
#include "temp_files.h"

namespace apfm {
namespace {

using testing::HasSubstr;

const std::string kPython = "/usr/bin/python3";

// A planner script in the test's folder, run by python3.
std::string script(const test::TempDir& dir, const std::string& body) {
  return kPython + " " + dir.write("planner.py", "import sys, json, time\n" + body);
}

bool processGone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

TEST(SplitCommandLineTest, AsAShellSplitsWithoutExpanding) {
  using V = std::vector<std::string>;
  EXPECT_EQ(splitCommandLine("python3 a.py  --x 1"), (V{"python3", "a.py", "--x", "1"}));
  EXPECT_EQ(splitCommandLine("'my planner' \"b c\" d\\ e"), (V{"my planner", "b c", "d e"}));
  EXPECT_EQ(splitCommandLine("a\"b\"'c'"), (V{"abc"}));
  EXPECT_EQ(splitCommandLine("\"\\\"q\\\\\" '$HOME' ~ *"), (V{"\"q\\", "$HOME", "~", "*"}));
  EXPECT_EQ(splitCommandLine("x ''"), (V{"x", ""}));
  EXPECT_THROW(splitCommandLine("a 'b"), Error);
  EXPECT_THROW(splitCommandLine("a \"b"), Error);
  EXPECT_THROW(splitCommandLine("   "), Error);
}

TEST(ExecPlannerTest, OneLineOutOneLineInStepAfterStep) {
  test::TempDir dir;
  ExecPlanner planner(script(dir, R"(
for line in sys.stdin:
    r = json.loads(line)
    print(json.dumps({"safe_angle_deg": r["step"] * 10}), flush=True)
)"),
                      5.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(planner.answer({{"step", k}}), (nlohmann::json{{"safe_angle_deg", k * 10}}));
  }
}

// The exec planner writes its request straight from the loop's request; it must be the very line
// the protocol's JSON object dumps to, whatever the request holds.
TEST(PlannerRequestLineTest, IsTheRequestObjectsDumpByteForByte) {
  Parameters params;
  Scan scan;
  scan.angle_min_rad = -3.1;
  scan.increment_rad = 0.0174532925199432957;
  scan.ranges_m = {0.5,
                   1.0 / 3.0,
                   std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN(),
                   3.4999998569488525,
                   1e-7,
                   12345.5};
  PlannerRequest request;
  request.step = 41;
  request.time_s = 4.1000000000000005;
  request.pose_world = Pose2D{2.19, -1.1, 0.7};
  request.scan = &scan;
  request.params = &params;
  const auto lineOf = [&] {
    std::string line = "kept:";
    appendPlannerRequestLine(request, line);
    return line;
  };
  EXPECT_EQ(lineOf(), "kept:" + plannerRequestJson(request).dump());
  request.goal_world = Eigen::Vector2d(-0.25, 7.0);
  scan.range_max_m = 3.5;
  params.robot.name = "bad\xff\"name\"";
  params.robot.footprint_m = {{0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}};
  EXPECT_EQ(lineOf(), "kept:" + plannerRequestJson(request).dump(
                                    -1, ' ', false, nlohmann::json::error_handler_t::replace));
  scan.ranges_m.clear();
  EXPECT_EQ(lineOf(), "kept:" + plannerRequestJson(request).dump(
                                    -1, ' ', false, nlohmann::json::error_handler_t::replace));
}

TEST(ExecPlannerTest, SendsTheRequestLineItWasGiven) {
  test::TempDir dir;
  ExecPlanner planner(script(dir, R"(
for line in sys.stdin:
    print(json.dumps({"line": line}), flush=True)
)"),
                      5.0);
  Parameters params;
  Scan scan;
  scan.increment_rad = 0.5;
  scan.ranges_m = {1.25, std::numeric_limits<double>::infinity()};
  PlannerRequest request;
  request.step = 3;
  request.scan = &scan;
  request.params = &params;
  EXPECT_EQ(planner.answerRequest(request).at("line"), plannerRequestJson(request).dump() + "\n");
}

TEST(ExecPlannerTest, AProgramThatCannotStartFailsAtItsFirstAnswer) {
  ExecPlanner planner("/nonexistent/planner --x", 5.0);
  EXPECT_THAT(test::errorOf([&] { planner.answer({}); }), HasSubstr("cannot start"));
}

struct Failure {
  const char* label;
  const char* body;
  const char* says;
};

TEST(ExecPlannerTest, EveryFailureIsAPlannerErrorAndEndsTheProcess) {
  const Failure failures[] = {
      {"exit", "sys.stdin.readline()\nsys.exit(3)\n", "exited with status 3"},
      {"junk", "sys.stdin.readline()\nprint('hello', flush=True)\ntime.sleep(30)\n",
       "not a JSON object: 'hello'"},
      {"array", "sys.stdin.readline()\nprint('[1, 2]', flush=True)\ntime.sleep(30)\n",
       "not a JSON object"},
      {"timeout", "sys.stdin.readline()\ntime.sleep(30)\n", "no answer within 0.3 s"},
      {"huge",
       "sys.stdin.readline()\nsys.stdout.write('x' * (65 << 20))\nsys.stdout.flush()\n"
       "time.sleep(30)\n",
       "longer than 64 MiB"},
      {"closed", "import os\nos.close(1)\ntime.sleep(30)\n", "before answering"},
  };
  for (const Failure& f : failures) {
    test::TempDir dir;
    // Only the timeout case may be short: a Python start-up on a loaded machine (or under ASan)
    // can take longer than 0.3 s, which would turn every other failure into a timeout.
    ExecPlanner planner(script(dir, f.body), f.label == std::string("timeout") ? 0.3 : 30.0);
    const pid_t pid = planner.pid();
    ASSERT_GT(pid, 0) << f.label;
    bool threw = false;
    try {
      planner.answer({{"step", 0}});
    } catch (const PlannerError& e) {
      threw = true;
      EXPECT_THAT(e.what(), HasSubstr(f.says)) << f.label;
    }
    EXPECT_TRUE(threw) << f.label;
    EXPECT_EQ(planner.pid(), -1) << f.label;
    EXPECT_TRUE(processGone(pid)) << f.label;  // killed and reaped: no zombie
  }
}

TEST(ExecPlannerTest, TheDestructorEndsAPlannerThatIgnoresEndOfInput) {
  test::TempDir dir;
  pid_t pid = -1;
  {
    ExecPlanner planner(script(dir,
                               "sys.stdin.readline()\nprint('{}', flush=True)\n"
                               "sys.stdin.read()\ntime.sleep(60)\n"),
                        5.0);
    pid = planner.pid();
    EXPECT_EQ(planner.answer({}), nlohmann::json::object());
  }
  EXPECT_TRUE(processGone(pid));
}

}  // namespace
}  // namespace apfm
