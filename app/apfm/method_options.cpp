#include "method_options.h"

#include "apfm/kernel.h"
#include "apfm/method_registry.h"
#include "apfm/parameters_file.h"

namespace apfm::cli {

void addMethodOptions(CLI::App& cmd, MethodOptions& opt) {
  cmd.add_option("--params", opt.params_file, "Parameters file (JSON)");
  cmd.add_option("--threshold", opt.threshold, "Obstacle threshold distance (m)");
  cmd.add_option("--gamma", opt.gamma, "Attractive gain");
  cmd.add_option("--goal-deg", opt.goal_deg, "Goal direction in the robot frame (degrees)");
  std::string kernels;
  for (const auto& k : kernelNames()) kernels += (kernels.empty() ? "" : "|") + k;
  cmd.add_option("--method", opt.method,
                 "The method, one word: " + methodWordsText() +
                     " (the older 'apfm' with --kernel still works)");
  cmd.add_option("--kernel", opt.kernel, "The APFM's potential function: " + kernels);
  cmd.add_option("--planner-timeout", opt.planner_timeout,
                 "exec: planners: the longest wait for an answer (s, default 5)");
  cmd.add_option("--planner-cpu", opt.planner_cpu,
                 "exec: planners: auto (a fast planner shares the run's CPU) or any (never "
                 "pinned, for a planner with threads of its own)")
      ->check(CLI::IsMember({"auto", "any"}));
  cmd.add_option("--robot-width", opt.robot_width, "Robot diameter (m)");
  cmd.add_option("--range-max", opt.range_max, "LiDAR range (m)");
}

Parameters resolveParameters(const MethodOptions& opt, std::optional<double> sensor_range_max_m,
                             const Parameters& base) {
  Parameters p = opt.params_file.empty() ? base : readParametersFile(opt.params_file, base);
  if (sensor_range_max_m) p.range_max = *sensor_range_max_m;
  if (opt.threshold) p.threshold = *opt.threshold;
  if (opt.gamma) p.gamma = *opt.gamma;
  if (opt.goal_deg) p.goal_deg = *opt.goal_deg;
  if (opt.robot_width) p.robot_width = *opt.robot_width;
  if (opt.range_max) p.range_max = *opt.range_max;
  // "apfm" is the older spelling of the APFM with --kernel's kernel; any other word is the
  // registry's (laplace, dwa, exec:COMMAND, ...).
  if (opt.method && *opt.method == "apfm") {
    p.method = "apfm";
  } else if (opt.method) {
    applyMethodWord(*opt.method, p);
  }
  if (opt.kernel) p.kernel = *opt.kernel;
  if (opt.planner_timeout) p.planner_timeout = *opt.planner_timeout;
  if (opt.planner_cpu) p.planner_cpu = *opt.planner_cpu;
  p.validate();
  return p;
}

}  // namespace apfm::cli
