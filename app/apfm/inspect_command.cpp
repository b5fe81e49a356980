#include <algorithm>
#include <iostream>
#include <limits>

#include "apfm/bag/run_reader.h"
#include "command.h"

namespace apfm::cli {
namespace {

nlohmann::json bagToJson(const bag::BagInfo& info) {
  nlohmann::json topics = nlohmann::json::array();
  for (const bag::TopicInfo& t : info.topics) {
    topics.push_back({{"name", t.name}, {"type", t.type}, {"count", t.count}});
  }
  return {{"storage", info.storage},        {"files", info.files},
          {"duration_s", info.durationS()}, {"start_time_ns", info.start_time_ns},
          {"messages", info.messages},      {"topics", topics}};
}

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
      "inspect",
      "Print one JSON line about a file: for a ROS 2 bag its storage, files, duration and topics "
      "(from its index or summary, without reading the messages); for a forces file or a "
      "recording (JSON or MCAP) a summary of what the plotter's loader reads");
  auto file = std::make_shared<std::string>();
  cmd->add_option("file", *file, "Bag (folder, .db3, .mcap), forces file or recording")->required();
  cmd->callback([file] {
    std::string warning;
    if (const auto info = bag::inspectBag(*file, &warning)) {
      if (!warning.empty()) std::cerr << "apfm: warning: " << warning << '\n';
      std::cout << bagToJson(*info).dump() << '\n';
      return;
    }
    const Run run = bag::loadRun(*file);
    for (const auto& w : run.warnings) std::cerr << "apfm: warning: " << w << '\n';
    std::cout << summarize(run).dump() << '\n';
  });
}

}  // namespace apfm::cli
