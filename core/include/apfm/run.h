#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apfm/frame.h"
#include "apfm/parameters.h"
#include "apfm/pose2d.h"

namespace apfm {

/// The `meta` block of a recording made by this project (formats.md, "Recording").
struct RecordingMeta {
  std::string format = "apfm-recording";
  int version = 1;
  std::optional<Parameters> parameters;
  nlohmann::json room;  ///< the room as a room file holds it (null when unknown)
  std::string status;   ///< "reached", "collision", "stuck", "max_steps" or "" (in progress)
  std::optional<Pose2D> final_pose;
};

/// A whole forces file: the frames in order (frame 0 first), and the meta block of a recording.
struct Run {
  std::vector<Frame> frames;
  std::optional<RecordingMeta> meta;
  /// The clock time frame 0 was taken at, in ns since the epoch (a ROS stamp), for runs recorded
  /// on a clock (a bag's first scan stamp). Frame times still count from frame 0; a recording
  /// keeps it as `meta.start_time_ns` and as its MCAP stamps (`start_time_ns + time * 1e9`).
  /// None for simulated runs, whose clock starts at 0.
  std::optional<std::int64_t> start_time_ns;
  std::vector<std::string> warnings;  ///< things a reader accepted but wants the user to know
};

}  // namespace apfm
