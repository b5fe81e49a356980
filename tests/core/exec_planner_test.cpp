#include "apfm/exec_planner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <latch>
#include <limits>
#include <random>
#include <thread>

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

// Every number of the line reads back as exactly the double the request held (bit for bit, the
// sign of zero too), and the line is the protocol's JSON object.
// `name` is the robot's name as the line must hold it.
void expectTheRequestsDocument(const std::string& line, const PlannerRequest& request,
                               const std::string& name) {
  const nlohmann::json read = nlohmann::json::parse(line);  // throws on invalid JSON
  nlohmann::json expected = plannerRequestJson(request);
  expected["robot"]["name"] = name;
  EXPECT_TRUE(read == expected);  // nlohmann compares doubles exactly (not printed: 4000 beams)
  const auto& ranges = read.at("scan").at("ranges");
  ASSERT_EQ(ranges.size(), request.scan->ranges_m.size());
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    const double r = request.scan->ranges_m[i];
    if (!std::isfinite(r)) {
      EXPECT_TRUE(ranges[i].is_null()) << i;
    } else {
      // A float in JSON, as the other numbers ("3.0", not "3"): a typed planner reads a double.
      EXPECT_TRUE(ranges[i].is_number_float()) << i << ": " << ranges[i].dump();
      EXPECT_EQ(std::bit_cast<std::uint64_t>(ranges[i].get<double>()),
                std::bit_cast<std::uint64_t>(r))
          << i << ": " << ranges[i].dump() << " for " << r;
    }
  }
  const auto& pose = read.at("pose");
  EXPECT_EQ(pose.at("x").get<double>(), request.pose_world.x_m);
  EXPECT_EQ(pose.at("y").get<double>(), request.pose_world.y_m);
  EXPECT_EQ(read.at("time_s").get<double>(), request.time_s);
}

// The exec planner writes its request straight from the loop's request, numbers by its own
// exact formatter: the very document the protocol's JSON object holds, whatever the request holds.
TEST(PlannerRequestLineTest, IsTheRequestObjectWithEveryNumberExact) {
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
                   12345.5,
                   0.0,
                   -0.0,
                   3.0,
                   0.001,
                   std::nextafter(0.001, 0.0),
                   9999999.999999998,
                   1e7,
                   -2.5e-300,
                   std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::max(),
                   -std::numeric_limits<double>::infinity()};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> metres(0.0, 40.0);
  for (int i = 0; i < 2000; ++i) scan.ranges_m.push_back(metres(random));
  for (int i = 0; i < 2000; ++i) {
    const std::uint64_t bits = random();
    const double any = std::bit_cast<double>(bits);
    scan.ranges_m.push_back(any);  // every exponent, NaNs and infinities among them
  }
  PlannerRequest request;
  request.step = 41;
  request.time_s = 4.1000000000000005;
  request.pose_world = Pose2D{2.19, -1.1, 0.7};
  request.scan = &scan;
  request.params = &params;
  const auto lineOf = [&] {
    std::string line = "kept:";
    appendPlannerRequestLine(request, line);
    EXPECT_EQ(line.substr(0, 5), "kept:");
    return line.substr(5);
  };
  expectTheRequestsDocument(lineOf(), request, params.robot.name);
  request.goal_world = Eigen::Vector2d(-0.25, 7.0);
  scan.range_max_m = 3.5;
  params.robot.name = "bad\xff\"name\"";
  params.robot.footprint_m = {{0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}};
  // The name's invalid UTF-8 is replaced, as a dump with error_handler_t::replace does.
  const std::string line = lineOf();
  const std::string replaced = "bad\xef\xbf\xbd\"name\"";  // U+FFFD, as UTF-8
  EXPECT_NE(line.find(nlohmann::json(replaced).dump()), std::string::npos);
  expectTheRequestsDocument(line, request, replaced);
  EXPECT_EQ(nlohmann::json::parse(line).at("robot").at("footprint"),
            (nlohmann::json{{0.1, 0.1}, {-0.1, 0.1}, {-0.1, -0.1}}));
  scan.ranges_m.clear();
  expectTheRequestsDocument(lineOf(), request, replaced);
  // The robot's text given apart is the same line.
  std::string given;
  appendPlannerRequestLine(request, plannerRobotText(params), given);
  EXPECT_EQ(given, lineOf());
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
  std::string expected;
  appendPlannerRequestLine(request, expected);
  EXPECT_EQ(planner.answerRequest(request).at("line"), expected + "\n");
  // The robot's text is kept from step to step, and made again when the parameters change.
  params.robot.name = "another";
  expected.clear();
  appendPlannerRequestLine(request, expected);
  EXPECT_THAT(expected, HasSubstr("another"));
  EXPECT_EQ(planner.answerRequest(request).at("line"), expected + "\n");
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

cpu_set_t affinityOf(pid_t pid) {  // 0: the calling thread
  cpu_set_t mask;
  CPU_ZERO(&mask);
  EXPECT_EQ(sched_getaffinity(pid, sizeof mask, &mask), 0);
  return mask;
}

// The one CPU of a mask, or -1 when it holds more or none.
int onlyCpu(const cpu_set_t& mask) {
  if (CPU_COUNT(&mask) != 1) return -1;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &mask)) return cpu;
  }
  return -1;
}

const char* const kAnswersAtOnce = R"(
for line in sys.stdin:
    print('{"v": 0, "w": 0}', flush=True)
)";

// The rule is tested, not the machine's speed: a limit of a day makes every planner fast, one of
// zero every planner slow.
constexpr double kEveryPlannerIsFast = 86400.0;

void answerTimes(ExecPlanner& planner, std::size_t times) {
  for (std::size_t k = 0; k < times; ++k) planner.answer({{"step", k}});
}

TEST(ExecPlannerCpuTest, AFastPlannerSharesOneCpuWithItsThreadUntilItEnds) {
  const cpu_set_t before = affinityOf(0);
  {
    test::TempDir dir;
    ExecPlanner planner(script(dir, kAnswersAtOnce), 30.0);
    planner.setFastAnswerLimit(kEveryPlannerIsFast);
    answerTimes(planner, ExecPlanner::kAnswersToDecide - 1);
    EXPECT_EQ(planner.pinnedCpu(), -1);  // not before the answers decide
    const cpu_set_t child_before = affinityOf(planner.pid());
    EXPECT_TRUE(CPU_EQUAL(&child_before, &before));
    answerTimes(planner, 1);
    const int cpu = planner.pinnedCpu();
    ASSERT_GE(cpu, 0);
    EXPECT_TRUE(CPU_ISSET(cpu, &before));
    EXPECT_EQ(onlyCpu(affinityOf(planner.pid())), cpu);
    EXPECT_EQ(onlyCpu(affinityOf(0)), cpu);
    answerTimes(planner, 5);
    EXPECT_EQ(planner.pinnedCpu(), cpu);
  }
  const cpu_set_t after = affinityOf(0);
  EXPECT_TRUE(CPU_EQUAL(&after, &before));  // the thread's own mask, back
}

TEST(ExecPlannerCpuTest, AFailedPlannerGivesTheThreadItsMaskBack) {
  const cpu_set_t before = affinityOf(0);
  test::TempDir dir;
  ExecPlanner planner(script(dir, R"(
for k, line in enumerate(sys.stdin):
    if k == 25:
        sys.exit(4)
    print('{"v": 0, "w": 0}', flush=True)
)"),
                      30.0);
  planner.setFastAnswerLimit(kEveryPlannerIsFast);
  answerTimes(planner, 25);
  ASSERT_GE(planner.pinnedCpu(), 0);
  EXPECT_THROW(answerTimes(planner, 1), PlannerError);
  EXPECT_EQ(planner.pinnedCpu(), -1);
  const cpu_set_t after = affinityOf(0);
  EXPECT_TRUE(CPU_EQUAL(&after, &before));
}

TEST(ExecPlannerCpuTest, AnyOrASlowPlannerIsNeverPinned) {
  const cpu_set_t before = affinityOf(0);
  test::TempDir dir;
  ExecPlanner any(script(dir, kAnswersAtOnce), 30.0, PlannerCpu::kAny);
  any.setFastAnswerLimit(kEveryPlannerIsFast);
  ExecPlanner slow(script(dir, kAnswersAtOnce), 30.0, PlannerCpu::kAuto);
  slow.setFastAnswerLimit(0.0);
  for (ExecPlanner* planner : {&any, &slow}) {
    answerTimes(*planner, ExecPlanner::kAnswersToDecide + 5);
    EXPECT_EQ(planner->pinnedCpu(), -1);
    const cpu_set_t child = affinityOf(planner->pid());
    EXPECT_TRUE(CPU_EQUAL(&child, &before));
    const cpu_set_t thread = affinityOf(0);
    EXPECT_TRUE(CPU_EQUAL(&thread, &before));
  }
}

TEST(ExecPlannerCpuTest, TwoRunsAtOnceTakeTwoCpus) {
  const cpu_set_t allowed = affinityOf(0);
  if (CPU_COUNT(&allowed) < 2) GTEST_SKIP() << "fewer than 2 CPUs allowed";
  test::TempDir dir;
  const std::string command = script(dir, kAnswersAtOnce);
  std::latch both_pinned(2);
  std::latch checked(1);
  int cpus[2] = {-1, -1};
  int child_cpus[2] = {-1, -1};
  int thread_cpus[2] = {-1, -1};
  auto run = [&](int i) {
    ExecPlanner planner(command, 30.0);
    planner.setFastAnswerLimit(kEveryPlannerIsFast);
    try {
      answerTimes(planner, ExecPlanner::kAnswersToDecide);
      cpus[i] = planner.pinnedCpu();
      child_cpus[i] = onlyCpu(affinityOf(planner.pid()));
      thread_cpus[i] = onlyCpu(affinityOf(0));
    } catch (const PlannerError&) {
      // left at -1: the expectations below fail
    }
    both_pinned.count_down();
    checked.wait();  // both pairs stay pinned until the other has looked
  };
  std::thread a(run, 0), b(run, 1);
  both_pinned.wait();
  checked.count_down();
  a.join();
  b.join();
  for (int i = 0; i < 2; ++i) {
    EXPECT_GE(cpus[i], 0) << i;
    EXPECT_EQ(child_cpus[i], cpus[i]) << i;
    EXPECT_EQ(thread_cpus[i], cpus[i]) << i;
  }
  EXPECT_NE(cpus[0], cpus[1]);
}

TEST(ExecPlannerCpuTest, TheWordsAreAutoAndAny) {
  EXPECT_EQ(plannerCpuFromWord("auto"), PlannerCpu::kAuto);
  EXPECT_EQ(plannerCpuFromWord("any"), PlannerCpu::kAny);
  EXPECT_THROW(plannerCpuFromWord("one"), Error);
  Parameters params;
  params.planner_cpu = "one";
  EXPECT_THAT(test::errorOf([&] { params.validate(); }), HasSubstr("planner_cpu"));
}

}  // namespace
}  // namespace apfm
