// The exec protocol's request line for a 360-beam scan (3.7 kB), what apfm writes to a planner
// every step: the previous writer (every number by nlohmann's shortest round-trip formatter, the
// robot's member built and dumped every step) against appendPlannerRequestLine with the robot's
// text kept for the run (what ExecPlanner does) and the exact 17-digit formatter.
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "apfm/method_planner.h"

namespace apfm::bench {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct Request {
  Parameters params;
  Scan scan;
  PlannerRequest request;
  Request() {
    scan.angle_min_rad = -179.0 / kRadToDeg;
    scan.increment_rad = 1.0 / kRadToDeg;
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> metres(0.12, 3.5);
    for (int i = 0; i < 360; ++i) {
      // A raycast's ranges: full-precision doubles, a few beams with no return.
      scan.ranges_m.push_back(i % 37 == 0 ? std::numeric_limits<double>::infinity()
                                          : metres(random));
    }
    request.step = 1234;
    request.time_s = 123.4;
    request.pose_world = Pose2D{2.1931234, -1.13412341, 0.7123412};
    request.goal_world = Eigen::Vector2d(5.0, 7.25);
    request.scan = &scan;
    request.params = &params;
  }
};

const Request& theRequest() {
  static const Request r;
  return r;
}

void number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  char buffer[64];
  out.append(buffer, nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, v));
}

// The writer before: the same layout, nlohmann's formatter, the robot's member made each step.
void previousLine(const PlannerRequest& r, std::string& out) {
  const Scan& scan = *r.scan;
  out += "{\"goal\":{\"x\":";
  number(out, r.goal_world->x());
  out += ",\"y\":";
  number(out, r.goal_world->y());
  out += "},\"pose\":{\"x\":";
  number(out, r.pose_world.x_m);
  out += ",\"y\":";
  number(out, r.pose_world.y_m);
  out += ",\"yaw_deg\":";
  number(out, r.pose_world.yaw_rad * kRadToDeg);
  out += "},\"robot\":";
  out += plannerRobotText(*r.params);
  out += ",\"scan\":{\"angle_increment_deg\":";
  number(out, scan.increment_rad * kRadToDeg);
  out += ",\"angle_min_deg\":";
  number(out, scan.angle_min_rad * kRadToDeg);
  out += ",\"range_max\":";
  number(out, r.params->range_max);
  out += ",\"range_min\":";
  number(out, r.params->robot.lidar_range_min_m);
  out += ",\"ranges\":[";
  for (std::size_t i = 0; i < scan.ranges_m.size(); ++i) {
    if (i > 0) out += ',';
    number(out, scan.ranges_m[i]);
  }
  out += "]},\"step\":";
  out += std::to_string(r.step);
  out += ",\"time_s\":";
  number(out, r.time_s);
  out += '}';
}

void baseline(benchmark::State& state) {
  const Request& r = theRequest();
  std::string line;
  for (auto _ : state) {
    line.clear();
    previousLine(r.request, line);
    benchmark::DoNotOptimize(line.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * line.size()));
}

void ours(benchmark::State& state) {
  const Request& r = theRequest();
  const std::string robot = plannerRobotText(r.params);
  std::string line;
  for (auto _ : state) {
    line.clear();
    appendPlannerRequestLine(r.request, robot, line);
    benchmark::DoNotOptimize(line.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * line.size()));
}

BENCHMARK(baseline)->Name("exec_request_line_360/baseline")->Unit(benchmark::kMicrosecond);
BENCHMARK(ours)->Name("exec_request_line_360/ours")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace apfm::bench
