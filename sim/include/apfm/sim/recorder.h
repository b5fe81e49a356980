#pragma once

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "apfm/frame.h"
#include "apfm/parameters.h"
#include "apfm/pose2d.h"
#include "apfm/run.h"

namespace apfm::bag {
class McapRecordingWriter;
}

namespace apfm::sim {

/// Collects the frames of a run into a recording (formats.md, "Recording"): the forces file the
/// paper's Plotter reads, with `meta` (parameters, room, status, final pose). Optionally journals
/// each frame as it comes, so that a killed run loses at most the frame in flight.
///
/// The journal is JSON Lines beside the output, `<output>.journal`: a first line
/// `{"format": "apfm-journal", "version": 1, "parameters": {...}, "room": {...}}`, then one line
/// per frame `{"frame": i, "forces": <forces element>, "lidar": <lidar element or null>}`, each
/// flushed as written. A successful write() removes it.
///
/// The recording is JSON or MCAP by the output's extension (`.json`, `.mcap`; bag/
/// recording_file.h). An MCAP recording can be streamed (stream()): its frames go to the file as
/// they come and are not kept.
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

  /// Streams the recording to `output_path` as frames come when it is an MCAP recording (`.mcap`),
  /// so that a run of any length is not held in memory; write(output_path) finishes that file.
  /// A JSON recording is written whole by write() (its `lidar` follows all of `forces`), so its
  /// frames are kept. Throws apfm::Error for an output that is neither `.json` nor `.mcap`.
  void stream(const std::string& output_path);

  /// Appends a frame (and journals it; streams it when streaming). Throws apfm::Error when the
  /// journal cannot be written.
  void addFrame(const Frame& frame);
  /// Sets how the run ended ("reached", "collision", "stuck", "max_steps") and its final pose.
  void finish(const std::string& status, const Pose2D& final_pose_world);

  /// The run so far (while streaming, its frames are in the file, not here).
  const Run& run() const { return run_; }
  /// Writes the recording atomically to `output_path` (`.json` or `.mcap`), then removes the
  /// journal. Throws apfm::Error; on failure the journal stays.
  void write(const std::string& output_path);

 private:
  Run run_;
  std::string journal_path_;
  std::ofstream journal_;
  std::string line_;        ///< the journal line being written
  std::size_t frames_ = 0;  ///< frames added (kept in run_ or streamed)
  std::string stream_path_;
  std::unique_ptr<bag::McapRecordingWriter> stream_;
};

}  // namespace apfm::sim
