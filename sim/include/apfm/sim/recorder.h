#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "apfm/frame.h"
#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/run.h"

namespace apfm::sim {

/// Collects the frames of a run into a recording (formats.md, "Recording"): the forces file the
/// paper's Plotter reads, with `meta` (parameters, room, status, final pose). Optionally journals
/// each frame as it comes, so that a killed run loses at most the frame in flight.
///
/// The journal is JSON Lines beside the output, `<output>.journal`: a first line
/// `{"format": "apfm-journal", "version": 1, "parameters": {...}, "room": {...}}`, then one line
/// per frame `{"frame": i, "forces": <forces element>, "lidar": <lidar element or null>}`, each
/// flushed as written. A successful write() removes it.
class Recorder {
 public:
  /// `room` is the room as a room file holds it (roomToJson).
  Recorder(const Parameters& params, nlohmann::json room);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Starts the journal of the recording that will be written to `output_path`. Throws
  /// apfm::Error when the journal cannot be created.
  void openJournal(const std::string& output_path);
  /// The journal's path for an output path.
  static std::string journalPath(const std::string& output_path);

  /// Appends a frame (and journals it). Throws apfm::Error when the journal cannot be written.
  void addFrame(const Frame& frame);
  /// Sets how the run ended ("reached", "reached_wall_ahead", "collision", "stuck",
  /// "max_steps") and its final pose.
  void finish(const std::string& status, const Pose2D& final_pose_world);

  const Run& run() const { return run_; }
  /// Writes the recording atomically to `output_path`, then removes the journal. Throws
  /// apfm::Error; on failure the journal stays.
  void write(const std::string& output_path);

 private:
  Run run_;
  std::string journal_path_;
  std::ofstream journal_;
  std::string line_;  ///< the journal line being written
};

}  // namespace apfm::sim
