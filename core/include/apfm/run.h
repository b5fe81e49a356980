#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apfm/frame.h"
#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/scan_store.h"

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
///
/// Frame i's scan is `frames[i].scan` when it has one, else scan i of `scans` when i <
/// scans.size(): a bag read with LoadOptions::compact_scans keeps its float32 scans there (half
/// the memory of doubles) and its frames without scans. Code that reads scans of a run that may
/// be compact goes through frameAt (or hasScan); expandScans turns it into a plain run.
struct Run {
  std::vector<Frame> frames;
  ScanStore scans;
  std::optional<RecordingMeta> meta;
  /// The clock time frame 0 was taken at, in ns since the epoch (a ROS stamp), for runs recorded
  /// on a clock (a bag's first scan stamp). Frame times still count from frame 0; a recording
  /// keeps it as `meta.start_time_ns` and as its MCAP stamps (`start_time_ns + time * 1e9`).
  /// None for simulated runs, whose clock starts at 0.
  std::optional<std::int64_t> start_time_ns;
  std::vector<std::string> warnings;  ///< things a reader accepted but wants the user to know

  /// True when frame i (< frames.size()) has a scan, its own or one in `scans`.
  bool hasScan(std::size_t i) const { return frames[i].scan || isStored(i); }
  /// True when frame i's scan is held in `scans` (frameAt must expand it).
  bool isStored(std::size_t i) const { return !frames[i].scan && i < scans.size(); }
  /// Frame i (< frames.size()) with its scan: frames[i] itself, or, when its scan is stored,
  /// `scratch` made a copy of it with the scan expanded (and returned).
  const Frame& frameAt(std::size_t i, Frame& scratch) const;
  /// Moves every stored scan into its frame and empties `scans`.
  void expandScans();
};

}  // namespace apfm
