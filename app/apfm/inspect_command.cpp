#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>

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

/// Up to this many LaserScans, `inspect` reads a bag's scans for their stamps by default (a
/// 20-minute bag at 10 Hz, about 0.1 s); beyond, it reads only the index, as it always did.
constexpr std::uint64_t kStampScanLimit = 12000;

/// The span of the scans' header stamps (what the plotter's time axis shows) beside the log
/// time's `duration_s`, and a note when the two differ: a simulation's stamps run on its own
/// clock, so a bag recorded over two hours of wall time may hold five minutes of simulated time.
void addStampSpan(nlohmann::json& out, const std::string& file, double log_span_s) {
  bag::LoadOptions options;
  options.compact_scans = true;
  Run run;
  try {
    run = bag::loadRun(file, options);
  } catch (const std::exception&) {
    return;  // a bag without scans (or one the reader refuses): its index is all there is to say
  }
  std::optional<double> first, last;
  for (const Frame& f : run.frames) {
    if (!f.time_s) continue;
    if (!first) first = f.time_s;
    last = f.time_s;
  }
  if (!first) return;
  const double stamps_s = *last - *first;
  out["scan_frames"] = run.frames.size();
  out["stamp_span_s"] = stamps_s;
  if (std::abs(stamps_s - log_span_s) > std::max(1.0, 0.01 * log_span_s)) {
    out["note"] =
        "duration_s is the log time from the first to the last message; stamp_span_s the scans' "
        "header stamps (the plotter's time), which run on the recording's own clock";
  }
}

}  // namespace

void addInspectCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "inspect",
      "Print one JSON line about a file: for a ROS 2 bag its storage, files, duration and topics "
      "(from its index or summary; and, see --stamps, its scans' header-stamp span); for a forces "
      "file or a recording (JSON or MCAP) a summary of what the plotter's loader reads");
  auto file = std::make_shared<std::string>();
  auto stamps = std::make_shared<std::string>("auto");
  cmd->add_option("file", *file, "Bag (folder, .db3, .mcap), forces file or recording")->required();
  cmd->add_option("--stamps", *stamps,
                  "For a bag: read its scans for stamp_span_s (their header stamps' span): auto "
                  "(when it holds at most " +
                      std::to_string(kStampScanLimit) +
                      " LaserScans, so that inspecting a long bag stays a read of its index), "
                      "always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  cmd->callback([file, stamps] {
    std::string warning;
    if (const auto info = bag::inspectBag(*file, &warning)) {
      if (!warning.empty()) std::cerr << "apfm: warning: " << warning << '\n';
      nlohmann::json out = bagToJson(*info);
      std::uint64_t scans = 0;
      for (const bag::TopicInfo& t : info->topics) {
        if (t.type == "sensor_msgs/msg/LaserScan") scans += t.count;
      }
      if (*stamps == "always" || (*stamps == "auto" && scans <= kStampScanLimit)) {
        addStampSpan(out, *file, info->durationS());
      }
      std::cout << out.dump() << '\n';
      return;
    }
    const Run run = bag::loadRun(*file);
    for (const auto& w : run.warnings) std::cerr << "apfm: warning: " << w << '\n';
    std::cout << summarize(run).dump() << '\n';
  });
}

}  // namespace apfm::cli
