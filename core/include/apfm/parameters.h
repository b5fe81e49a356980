#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "apfm/robot_model.h"

namespace apfm {

/// Bounds on the parameters' sizes, far past any robot's but short of where the fields' arithmetic
/// overflows (a gamma of 1e308 makes every attractive magnitude infinite) or the beam arithmetic
/// loses whole beams (an increment below 1e-6 degrees; see scan.h).
inline constexpr double kMaxParameterLengthM = 1e6;   ///< threshold, robot_width, range_max, ...
inline constexpr double kMaxParameterGain = 1e6;      ///< gamma, k_att, k_rep
inline constexpr double kMaxParameterAngleDeg = 1e6;  ///< |goal_deg|, |lidar_angle_min_deg|
inline constexpr double kMaxParameterSpeedMps = 1e3;
inline constexpr double kMaxParameterTimeS = 1e6;  ///< step_time

/// Every parameter of the method, the navigation loop and the simulated LiDAR.
/// Defaults are the paper's Table 2 (see shared/spec/laplace-apfm.md and formats.md).
/// Lengths in metres, times in seconds, angles in degrees (as in parameter files).
struct Parameters {
  // The method.
  double threshold = 1.0;  ///< m; a beam strictly closer is an obstacle beam
  /// m; the width the APFM enlarges obstacles by; for a disc robot (RobotModel::isDisc) also
  /// the disc's diameter. Naming a robot sets it to the model's width.
  double robot_width = 0.2;
  double range_max = 6.0;  ///< m; d_max of eq. (5)
  double gamma = 6.36;     ///< attractive gain, eq. (7)
  double goal_deg = 0.0;   ///< goal direction, robot frame
  std::string kernel = "laplace";
  /// The method as files store it: "apfm" (with kernel), "apf", "dwa", "vfh", "ftg", "exec"
  /// (with exec_command); method_registry.h maps it to and from the one-word name.
  std::string method = "apfm";
  double k_att = 1.0;            ///< apf attractive gain
  double k_rep = 1.0;            ///< apf repulsive gain
  std::string exec_command;      ///< method "exec": the planner's command line
  double planner_timeout = 5.0;  ///< s; method "exec": the longest wait for an answer
  /// Method "exec": "auto" (a fast planner shares one CPU with the run asking it) or "any"
  /// (never pinned: a planner with threads of its own); see apfm::PlannerCpu.
  std::string planner_cpu = "auto";
  /// The baselines' own parameters (dwa_*, vfh_*, ftg_*) by file name; one missing is its
  /// default (the registry's row gives names, units, defaults and bounds).
  std::map<std::string, double> method_values;

  // The loop.
  double speed = 0.1;           ///< m/s
  double step_time = 1.0;       ///< s
  double goal_tolerance = 0.2;  ///< m
  int max_steps = 500;          ///< frames at most
  /// "instant" (the paper's loop: turns take no time) or "max_rate" (a turn takes its angle over
  /// robot.max_turn_rate_rad_s, and frame times and the run's time include it).
  std::string turn_time = "instant";
  double time_limit = 0.0;     ///< s of simulated time, then the run ends as `timeout`; 0: none
  bool end_when_stuck = true;  ///< false: a local minimum runs on until another end

  /// The robot: footprint, LiDAR mount, limits (the paper's TurtleBot3 Burger by default).
  RobotModel robot;

  // The simulated LiDAR.
  double lidar_angle_min_deg = -179.0;
  double lidar_increment_deg = 1.0;
  int lidar_beams = 360;
  double lidar_height = 0.17;      ///< m above the floor, for Gazebo worlds
  double lidar_noise_sigma = 0.0;  ///< m, Gaussian range noise
  double lidar_dropout = 0.0;      ///< probability in [0, 1] that a beam returns nothing
  std::uint64_t seed = 1;

  bool operator==(const Parameters&) const = default;

  /// Throws apfm::Error with a message naming the offending parameter when a value is out of
  /// range (negative threshold, zero range, unknown kernel or method, ...).
  void validate() const;
};

}  // namespace apfm
