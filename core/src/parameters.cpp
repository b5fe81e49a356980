#include "apfm/parameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "apfm/error.h"
#include "apfm/kernel.h"
#include "apfm/method_registry.h"
#include "apfm/scan.h"

namespace apfm {
namespace {

void require(bool ok, const char* name, const std::string& must) {
  if (!ok) throw Error(std::string("parameter '") + name + "' " + must);
}

bool finite(double v) { return std::isfinite(v); }

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

/// Past its named bound a finite value is refused too: "must be at most 1e+06 (kMax...)".
void requireAtMost(double v, double bound, const char* name, const char* unit) {
  if (std::abs(v) > bound) {
    throw Error(std::string("parameter '") + name + "' must be at most " + number(bound) + unit +
                " in size, is " + number(v));
  }
}

}  // namespace

void Parameters::validate() const {
  require(finite(threshold) && threshold > 0.0, "threshold", "must be a positive length (m)");
  require(finite(robot_width) && robot_width >= 0.0, "robot_width", "must be a length >= 0 (m)");
  require(finite(range_max) && range_max > 0.0, "range_max", "must be a positive length (m)");
  require(finite(gamma) && gamma >= 0.0, "gamma", "must be a number >= 0");
  require(finite(goal_deg), "goal_deg", "must be a finite angle (degrees)");
  kernelByName(kernel);  // throws with the list of known kernels
  if (method == "exec" && exec_command.empty()) {
    throw Error("parameter 'exec_command' must name the planner's command (method exec)");
  }
  std::vector<std::string> stored;  // the registry's stored methods: apfm, apf, dwa, ...
  for (const Method& m : methods()) {
    if (std::find(stored.begin(), stored.end(), m.stored_method) == stored.end()) {
      stored.emplace_back(m.stored_method);
    }
  }
  if (std::find(stored.begin(), stored.end(), method) == stored.end()) {
    std::string list;
    for (const auto& s : stored) list += (list.empty() ? "" : ", ") + s;
    throw Error("parameter 'method' is '" + method + "'; known methods: " + list);
  }
  require(finite(planner_timeout) && planner_timeout > 0.0, "planner_timeout",
          "must be a positive time (s)");
  require(planner_cpu == "auto" || planner_cpu == "any", "planner_cpu", "must be auto or any");
  for (const auto& [name, value] : method_values) {
    const MethodParameter* p = methodParameterByName(name);
    if (p == nullptr || p->member != nullptr) {
      throw Error("parameter '" + name + "' is no method's parameter");
    }
    if (!finite(value) || value < p->min || value > p->max) {
      throw Error("parameter '" + name + "' must be from " + number(p->min) + " to " +
                  number(p->max) + (*p->unit ? std::string(" ") + p->unit : "") + ", is " +
                  number(value));
    }
  }
  require(finite(k_att) && k_att >= 0.0, "k_att", "must be a number >= 0");
  require(finite(k_rep) && k_rep >= 0.0, "k_rep", "must be a number >= 0");
  require(finite(speed) && speed >= 0.0, "speed", "must be a speed >= 0 (m/s)");
  require(finite(step_time) && step_time > 0.0, "step_time", "must be a positive time (s)");
  require(finite(goal_tolerance) && goal_tolerance > 0.0, "goal_tolerance",
          "must be a positive length (m)");
  require(max_steps >= 1, "max_steps", "must be at least 1");
  if (turn_time != "instant" && turn_time != "max_rate") {
    throw Error("parameter 'turn_time' is '" + turn_time + "'; known: instant, max_rate");
  }
  require(finite(time_limit) && time_limit >= 0.0, "time_limit",
          "must be a time >= 0 (s; 0: no limit)");
  robot.validate();
  require(finite(lidar_angle_min_deg), "lidar_angle_min_deg", "must be a finite angle (degrees)");
  require(finite(lidar_increment_deg) && lidar_increment_deg != 0.0, "lidar_increment_deg",
          "must be a non-zero finite angle (degrees)");
  require(std::abs(lidar_increment_deg) >= kMinScanIncrementDeg &&
              std::abs(lidar_increment_deg) <= kMaxScanIncrementDeg,
          "lidar_increment_deg", "must be from 1e-06 to 3600 degrees in size");
  require(lidar_beams >= 1 && lidar_beams <= 1000000, "lidar_beams",
          "must be a whole number from 1 to 1000000");
  require(finite(lidar_height), "lidar_height", "must be a finite height (m)");
  require(finite(lidar_noise_sigma) && lidar_noise_sigma >= 0.0, "lidar_noise_sigma",
          "must be a length >= 0 (m)");
  for (const auto& [v, name] : {std::pair{threshold, "threshold"},
                                {robot_width, "robot_width"},
                                {range_max, "range_max"},
                                {goal_tolerance, "goal_tolerance"},
                                {lidar_height, "lidar_height"},
                                {lidar_noise_sigma, "lidar_noise_sigma"}}) {
    requireAtMost(v, kMaxParameterLengthM, name, " m");
  }
  for (const auto& [v, name] : {std::pair{gamma, "gamma"}, {k_att, "k_att"}, {k_rep, "k_rep"}}) {
    requireAtMost(v, kMaxParameterGain, name, "");
  }
  requireAtMost(goal_deg, kMaxParameterAngleDeg, "goal_deg", " degrees");
  requireAtMost(lidar_angle_min_deg, kMaxParameterAngleDeg, "lidar_angle_min_deg", " degrees");
  requireAtMost(speed, kMaxParameterSpeedMps, "speed", " m/s");
  requireAtMost(step_time, kMaxParameterTimeS, "step_time", " s");
  require(finite(lidar_dropout) && lidar_dropout >= 0.0 && lidar_dropout <= 1.0, "lidar_dropout",
          "must be a probability from 0 to 1");
}

}  // namespace apfm
