#include <algorithm>
#include <iostream>
#include <limits>

#include "apfm/forces_file.h"
#include "command.h"

namespace apfm::cli {
namespace {

nlohmann::json summarize(const Run& run) {
  double angle_min = std::numeric_limits<double>::infinity();
  double angle_max = -angle_min, total_min = angle_min, total_max = -angle_min;
  bool has_lidar = false;
  for (const Frame& f : run.frames) {
    has_lidar = has_lidar || f.scan.has_value();
    for (const FieldSeries* s : {&f.repulsive, &f.attractive, &f.total}) {
      for (const FieldSample& x : *s) {
        angle_min = std::min(angle_min, x.angle_deg);
        angle_max = std::max(angle_max, x.angle_deg);
      }
    }
    for (const FieldSample& x : f.total) {
      total_min = std::min(total_min, x.magnitude);
      total_max = std::max(total_max, x.magnitude);
    }
  }
  auto orNull = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json beams = {{"repulsive", 0}, {"attractive", 0}, {"total", 0}};
  if (!run.frames.empty()) {
    const Frame& f = run.frames.front();
    beams = {{"repulsive", f.repulsive.size()},
             {"attractive", f.attractive.size()},
             {"total", f.total.size()}};
  }
  nlohmann::json out = {{"frames", run.frames.size()},
                        {"beams", beams},
                        {"has_lidar", has_lidar},
                        {"angle_min_deg", orNull(angle_min)},
                        {"angle_max_deg", orNull(angle_max)},
                        {"total_min", orNull(total_min)},
                        {"total_max", orNull(total_max)}};
  if (run.meta) {
    out["format"] = run.meta->format;
    out["version"] = run.meta->version;
    out["status"] = run.meta->status;
  }
  return out;
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "inspect", "Load a forces file or a recording with the plotter's loader and print a summary");
  auto file = std::make_shared<std::string>();
  cmd->add_option("file", *file, "Forces file or recording (JSON)")->required();
  cmd->callback([file] {
    const Run run = readForcesFile(*file);
    for (const auto& w : run.warnings) std::cerr << "apfm: warning: " << w << '\n';
    std::cout << summarize(run).dump() << '\n';
  });
}

}  // namespace apfm::cli
