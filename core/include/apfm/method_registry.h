#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "apfm/frame.h"
#include "apfm/method_planner.h"
#include "apfm/parameters.h"
#include "apfm/planner.h"

namespace apfm {

/// One parameter of a method: its name in parameter files, meaning, unit, default and bounds.
/// `member` points at its Parameters member when it has one (the APFM's threshold, ...); the
/// baselines' own parameters live in Parameters::method_values under `name`.
struct MethodParameter {
  const char* name;
  const char* unit;  ///< "m", "m/s", "deg", "" for a pure number
  double default_value;
  double min;
  double max;
  const char* description;
  double Parameters::*member = nullptr;
};

/// One method: the one place it is named, described, given its parameters and built. A method
/// is one word everywhere (`--methods`, `--method`, results.csv, the plotter): the row's `name`,
/// or for `exec` the word `exec:COMMAND`.
struct Method {
  const char* name;
  const char* description;
  /// The Parameters::method (and, for the APFM's kernels, Parameters::kernel) the word stands
  /// for: parameter files keep writing these, so files of older versions read as before.
  const char* stored_method;
  const char* stored_kernel;  ///< "" when the method has no kernel
  std::vector<MethodParameter> parameters;
  /// Builds the method for one run (validated parameters).
  std::unique_ptr<MethodPlanner> (*make)(const Parameters& params);
  /// Builds the scan-to-fields solver the plotter and `apfm resolve` re-solve frames with, or
  /// nullptr when the method has no fields of its own.
  std::unique_ptr<Planner> (*fields)(const Parameters& params);
};

/// Every method, in the order help and summaries list them. Adding a method is its file and its
/// row in method_registry.cpp.
const std::vector<Method>& methods();
/// The row for a method word ("laplace", "dwa", "exec:python3 p.py" -> exec); throws
/// apfm::Error listing the known words (with a "did you mean") for another.
const Method& methodByName(std::string_view word);
/// The words of every row ("exec" as `exec:COMMAND`), comma-separated, for help texts.
std::string methodWordsText();
/// The method word `params` stands for (its method, kernel and exec command).
std::string methodWord(const Parameters& params);
/// Sets params' method (and kernel, exec command) to the method `word` names.
void applyMethodWord(std::string_view word, Parameters& params);
/// The value of one of the method's parameters in `params` (its default when not set).
double methodParameterValue(const Parameters& params, const MethodParameter& parameter);
void setMethodParameterValue(Parameters& params, const MethodParameter& parameter, double value);
/// The parameter of any method that has this file name (nullptr for none): parameter files read
/// the baselines' keys through it.
const MethodParameter* methodParameterByName(std::string_view name);
/// A method word as part of a file name: "exec:python3 p.py" -> "exec_python3_p.py" (letters,
/// digits, '.', '-' and '_' kept, the rest '_', at most 80 bytes).
std::string methodFileWord(std::string_view word);
/// Builds the method `params` names for one run.
std::unique_ptr<MethodPlanner> makeMethodPlanner(const Parameters& params);

/// A velocity command within the robot's limits (v within +-max_speed_mps, w within
/// +-max_turn_rate_rad_s): the values the loop applies and records. A heading is left as it is.
void clampToRobot(PlannerCommand& command, const Parameters& params);
/// The frame a command makes of its scan: the fields when it has some, the safe direction (or
/// the velocity command), the debug values. No time or pose.
Frame frameFromCommand(const Scan& scan, const PlannerCommand& command);
/// One scan through the method `params` names, as the first step of a run at `pose` with no goal
/// point (the goal direction params.goal_deg): `apfm fields` and `apfm scan --method` for every
/// method, the fields' ones and the others alike.
Frame planScanFrame(const Scan& scan, const Parameters& params, const Pose2D& pose = {});

}  // namespace apfm
