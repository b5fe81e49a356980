#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "apfm/parameters.h"

namespace apfm::cli {

/// The method's command-line options shared by the subcommands that solve scans. Each flag,
/// when given, wins over the parameters file, which wins over the defaults.
struct MethodOptions {
  std::string params_file;
  std::optional<double> threshold, gamma, goal_deg, robot_width, range_max, planner_timeout;
  std::optional<std::string> kernel, method, planner_cpu;
};

void addMethodOptions(CLI::App& cmd, MethodOptions& opt);

/// Defaults (or `base`), then the parameters file, then `sensor_range_max_m` (a scan file's own
/// range), then the flags; validated. Throws apfm::Error. `base` stands for the defaults where a
/// run brings its own parameters.
Parameters resolveParameters(const MethodOptions& opt,
                             std::optional<double> sensor_range_max_m = std::nullopt,
                             const Parameters& base = Parameters{});

}  // namespace apfm::cli
