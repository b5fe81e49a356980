#include "apfm/method_registry.h"

#include <algorithm>
#include <cctype>

#include "apfm/angles.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/nearest_name.h"
#include "methods.h"

namespace apfm {
namespace {

constexpr const char* kExecPrefix = "exec:";

// The APFM's and the APF's parameters are Parameters members (parameter files have always had
// them); the baselines' are their own keys. Defaults and sources: README, "Methods".
std::vector<MethodParameter> apfmParameters() {
  return {
      {"threshold", "m", 1.0, 1e-9, kMaxParameterLengthM, "a beam closer is an obstacle beam",
       &Parameters::threshold},
      {"robot_width", "m", 0.2, 0.0, kMaxParameterLengthM, "obstacles are enlarged by it",
       &Parameters::robot_width},
      {"range_max", "m", 6.0, 1e-9, kMaxParameterLengthM, "d_max of eq. (5)",
       &Parameters::range_max},
      {"gamma", "", 6.36, 0.0, kMaxParameterGain, "attractive gain, eq. (7)", &Parameters::gamma},
  };
}

std::vector<MethodParameter> apfParameters() {
  return {
      {"threshold", "m", 1.0, 1e-9, kMaxParameterLengthM, "a beam closer is an obstacle beam",
       &Parameters::threshold},
      {"range_max", "m", 6.0, 1e-9, kMaxParameterLengthM, "the field's reach",
       &Parameters::range_max},
      {"k_att", "", 1.0, 0.0, kMaxParameterGain, "attractive gain, eq. (1)", &Parameters::k_att},
      {"k_rep", "", 1.0, 0.0, kMaxParameterGain, "repulsive gain, eq. (2)", &Parameters::k_rep},
  };
}

// Fox, Burgard, Thrun 1997, with PythonRobotics' dynamic_window_approach.py defaults where the
// paper gives none (accelerations, prediction, cost gains); the top speed is `speed` (within
// the robot's), the top turn rate the robot's.
std::vector<MethodParameter> dwaParameters() {
  return {
      {"dwa_min_speed", "m/s", 0.0, 0.0, kMaxParameterSpeedMps,
       "slowest forward speed sampled (PythonRobotics: -0.5; this robot drives forwards)"},
      {"dwa_max_accel", "m/s^2", 0.2, 1e-9, 1e6, "translational acceleration (PythonRobotics)"},
      {"dwa_max_yaw_accel", "deg/s^2", 40.0, 1e-9, 1e8,
       "rotational acceleration (PythonRobotics max_delta_yaw_rate)"},
      {"dwa_predict_time", "s", 3.0, 1e-3, 1e3, "how far ahead an arc is rolled out"},
      {"dwa_dt", "s", 0.1, 1e-3, 1e3, "the rollout's time step"},
      {"dwa_v_samples", "", 11, 1, 1000, "speeds sampled across the window"},
      {"dwa_w_samples", "", 21, 1, 1000, "turn rates sampled across the window"},
      {"dwa_goal_gain", "", 0.15, 0.0, 1e6, "to_goal_cost_gain (PythonRobotics)"},
      {"dwa_speed_gain", "", 1.0, 0.0, 1e6, "speed_cost_gain (PythonRobotics)"},
      {"dwa_obstacle_gain", "", 1.0, 0.0, 1e6, "obstacle_cost_gain (PythonRobotics)"},
  };
}

// Ulrich and Borenstein 1998 (VFH+), with Player's vfh driver defaults for the grid.
std::vector<MethodParameter> vfhParameters() {
  return {
      {"vfh_cell_size", "m", 0.1, 1e-3, 100.0, "the active window's cell (Player: 0.1 m)"},
      {"vfh_window_cells", "", 61, 3, 10001, "the active window's width in cells (Player: 61)"},
      {"vfh_sector_deg", "deg", 5.0, 0.1, 90.0, "the histogram's sector (Player: 5 deg)"},
      {"vfh_safety", "m", 0.1, 0.0, kMaxParameterLengthM,
       "added to the robot's radius for enlargement (Player safety_dist_0ms: 0.1 m)"},
      {"vfh_threshold_low", "", 2.0, 0.0, 1e9, "tau_low of the binary histogram"},
      {"vfh_threshold_high", "", 3.0, 0.0, 1e9, "tau_high of the binary histogram"},
      {"vfh_wide_sectors", "", 16, 1, 1000, "s_max: a wider valley is wide (paper: 16)"},
      {"vfh_mu1", "", 5.0, 0.0, 1e6, "weight of the goal direction (paper: 5)"},
      {"vfh_mu2", "", 2.0, 0.0, 1e6, "weight of the robot's heading (paper: 2)"},
      {"vfh_mu3", "", 2.0, 0.0, 1e6, "weight of the previous direction (paper: 2)"},
  };
}

// Sezer and Gokasan 2012.
std::vector<MethodParameter> ftgParameters() {
  return {
      {"threshold", "m", 1.0, 1e-9, kMaxParameterLengthM, "a beam closer is an obstacle",
       &Parameters::threshold},
      {"ftg_alpha", "m", 100.0, 0.0, 1e9, "weight of the gap against the goal (paper: 100)"},
      {"ftg_fov_deg", "deg", 180.0, 1.0, 360.0,
       "the field of view gaps are sought in (paper: 180)"},
  };
}

std::vector<MethodParameter> execParameters() {
  return {
      {"planner_timeout", "s", 5.0, 1e-3, kMaxParameterTimeS, "longest wait for an answer",
       &Parameters::planner_timeout},
  };
}

const std::vector<Method>& table() {
  static const std::vector<Method> rows = {
      {"laplace", "APFM, Laplace kernel (the paper's)", "apfm", "laplace", apfmParameters(),
       makeFieldMethod, makeApfmFields},
      {"gaussian", "APFM, Gaussian kernel", "apfm", "gaussian", apfmParameters(), makeFieldMethod,
       makeApfmFields},
      {"sech", "APFM, hyperbolic secant kernel", "apfm", "sech", apfmParameters(), makeFieldMethod,
       makeApfmFields},
      {"logistic", "APFM, logistic kernel", "apfm", "logistic", apfmParameters(), makeFieldMethod,
       makeApfmFields},
      {"apf", "classic artificial potential field (Khatib; eq. 1-3)", "apf", "", apfParameters(),
       makeFieldMethod, makeApfFields},
      {"dwa", "Dynamic Window Approach (Fox, Burgard, Thrun 1997): velocity commands", "dwa", "",
       dwaParameters(), makeDwaMethod, nullptr},
      {"vfh", "VFH+ (Ulrich, Borenstein 1998): a polar histogram's valleys", "vfh", "",
       vfhParameters(), makeVfhMethod, nullptr},
      {"ftg", "Follow the Gap (Sezer, Gokasan 2012): the widest gap and the goal", "ftg", "",
       ftgParameters(), makeFtgMethod, nullptr},
      {"exec", "your own planner: exec:COMMAND, JSON Lines on its stdin/stdout", "exec", "",
       execParameters(), makeExecMethod, nullptr},
  };
  return rows;
}

}  // namespace

const std::vector<Method>& methods() { return table(); }

const Method& methodByName(std::string_view word) {
  const std::string_view key = word.starts_with(kExecPrefix) ? "exec" : word;
  for (const Method& m : table()) {
    if (key == m.name && key != "exec") return m;
    if (key == "exec" && std::string_view(m.name) == "exec") {
      if (word.size() <= std::string_view(kExecPrefix).size()) {
        throw Error("method 'exec:' names no command (exec:COMMAND)");
      }
      return m;
    }
  }
  std::vector<std::string> names;
  for (const Method& m : table()) names.emplace_back(m.name);
  const auto near = nearestName(std::string(word), names);
  throw Error("unknown method '" + std::string(word) + "'" +
              (near ? "; did you mean '" + *near + "'?" : "") + " (known: " + methodWordsText() +
              ")");
}

std::string methodWordsText() {
  std::string out;
  for (const Method& m : table()) {
    out += out.empty() ? "" : ", ";
    out += std::string_view(m.name) == "exec" ? std::string(kExecPrefix) + "COMMAND" : m.name;
  }
  return out;
}

std::string methodWord(const Parameters& params) {
  if (params.method == "exec") return kExecPrefix + params.exec_command;
  for (const Method& m : table()) {
    if (params.method != m.stored_method) continue;
    if (*m.stored_kernel == '\0' || params.kernel == m.stored_kernel) return m.name;
  }
  return params.method == "apfm" ? params.kernel : params.method;
}

void applyMethodWord(std::string_view word, Parameters& params) {
  const Method& m = methodByName(word);
  params.method = m.stored_method;
  if (*m.stored_kernel != '\0') params.kernel = m.stored_kernel;
  if (params.method == "exec") {
    params.exec_command = std::string(word.substr(std::string_view(kExecPrefix).size()));
  }
}

double methodParameterValue(const Parameters& params, const MethodParameter& parameter) {
  if (parameter.member) return params.*parameter.member;
  const auto it = params.method_values.find(parameter.name);
  return it == params.method_values.end() ? parameter.default_value : it->second;
}

void setMethodParameterValue(Parameters& params, const MethodParameter& parameter, double value) {
  if (parameter.member) {
    params.*parameter.member = value;
  } else {
    params.method_values[parameter.name] = value;
  }
}

const MethodParameter* methodParameterByName(std::string_view name) {
  for (const Method& m : table()) {
    for (const MethodParameter& p : m.parameters) {
      if (name == p.name) return &p;
    }
  }
  return nullptr;
}

std::string methodFileWord(std::string_view word) {
  std::string out(word.substr(0, 80));
  for (char& c : out) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  }
  return out;
}

std::unique_ptr<MethodPlanner> makeMethodPlanner(const Parameters& params) {
  params.validate();
  return methodByName(methodWord(params)).make(params);
}

void clampToRobot(PlannerCommand& command, const Parameters& params) {
  if (!command.velocity) return;
  command.v_mps =
      std::clamp(command.v_mps, -params.robot.max_speed_mps, params.robot.max_speed_mps);
  command.w_rad_s = std::clamp(command.w_rad_s, -params.robot.max_turn_rate_rad_s,
                               params.robot.max_turn_rate_rad_s);
}

Frame frameFromCommand(const Scan& scan, const PlannerCommand& command) {
  Frame frame;
  if (command.has_fields) {
    frame = frameFromSolution(scan, command.solution);
  } else {
    frame.scan = scan;
  }
  if (command.velocity) {
    frame.safe_angle_deg.reset();
    frame.command_v_mps = command.v_mps;
    frame.command_w_rad_s = command.w_rad_s;
  } else if (!command.has_fields || command.safe_angle_rad != command.solution.safe_angle_rad) {
    frame.safe_angle_deg = radToDeg(wrapAngle(command.safe_angle_rad));
  }
  frame.debug = command.debug;
  return frame;
}

Frame planScanFrame(const Scan& scan, const Parameters& params, const Pose2D& pose) {
  const auto method = makeMethodPlanner(params);
  PlannerRequest request;
  request.pose_world = pose;
  request.goal_rad = degToRad(params.goal_deg);
  request.scan = &scan;
  request.params = &params;
  PlannerCommand command;
  method->plan(request, command);
  clampToRobot(command, params);
  return frameFromCommand(scan, command);
}

}  // namespace apfm

namespace apfm {

double robotRadiusM(const Parameters& params) {
  const RobotModel& r = params.robot;
  if (r.isDisc()) return 0.5 * params.robot_width + r.padding_m;
  double farthest = 0.0;
  for (const auto& p : r.footprint_m) farthest = std::max(farthest, p.norm());
  // A padded corner moves out along its bisector; sqrt(2) covers right angles (rectangles).
  return farthest + r.padding_m * 1.4142135623730951;
}

}  // namespace apfm
