#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "apfm/bag/recording_file.h"
#include "apfm/frame.h"
#include "apfm/parameters.h"
#include "apfm/run.h"

namespace apfm::bag {
class McapRecordingWriter;
}
namespace apfm::sim {
class Recorder;
}

namespace apfm::plotter {

/// What a connection to a robot records (Record, `--record OUT`): every frame received, solved,
/// journalled as a live simulation's are (sim::Recorder's journal beside the output, so that a
/// crash loses at most the frame in flight) and written atomically by finish(). A `.json` output
/// is the JSON recording; a `.mcap` output is the layout `apfm resolve` writes, streamed as
/// frames come, plus the robot's own messages as received on `/robot<topic>` (`/robot/scan`,
/// `/robot/odom`: CDR with the schema the server advertised). Frame times count from the
/// recording's first frame, whose stamp is the recording's start_time_ns. Nothing is on disk before
/// the first frame. Qt-free; used on the connection's thread only.
class RobotRecording {
 public:
  /// Throws apfm::Error for an output that is neither `.json` nor `.mcap`.
  RobotRecording(std::string path, const apfm::Parameters& params);
  ~RobotRecording();
  RobotRecording(const RobotRecording&) = delete;
  RobotRecording& operator=(const RobotRecording&) = delete;

  /// The topic a robot's topic is recorded under in the MCAP ("/robot" + topic).
  static std::string rawTopic(const std::string& topic);

  /// Frame `frame` (its time counts from `start_ns`, the first scan's stamp). The first frame
  /// opens the journal (and the MCAP). Throws apfm::Error when the journal cannot be written.
  void addFrame(const apfm::Frame& frame, std::int64_t start_ns);
  /// A message as received (MCAP only; kept until the first frame when it comes before it).
  void addRaw(const std::string& topic, const std::string& type, const std::string& definition,
              std::int64_t stamp_ns, std::span<const std::byte> cdr);
  std::size_t frames() const { return frames_; }
  const std::string& path() const { return path_; }
  /// Writes the recording to its path (atomically) and removes the journal. Throws apfm::Error
  /// (the journal stays then); with no frame there is nothing to write and it throws too.
  void finish();
  /// Forgets what was recorded: the journal is removed, nothing is written.
  void discard();

 private:
  struct PendingRaw {
    std::string topic, type, definition;
    std::int64_t stamp_ns;
    std::vector<std::byte> cdr;
  };
  void writeRaw(const std::string& topic, const std::string& type, const std::string& definition,
                std::int64_t stamp_ns, std::span<const std::byte> cdr);
  apfm::RecordingMeta meta() const;

  std::string path_;
  apfm::Parameters params_;
  apfm::bag::RecordingFormat format_;
  std::unique_ptr<apfm::sim::Recorder> journal_;
  std::unique_ptr<apfm::bag::McapRecordingWriter> mcap_;
  apfm::Run run_;  ///< a JSON recording's frames (an MCAP's are in the file)
  std::optional<std::int64_t> start_ns_;
  double offset_s_ = 0.0;  ///< the session's time of the recording's first frame (seconds)
  std::vector<PendingRaw> pending_;
  std::size_t frames_ = 0;
};

}  // namespace apfm::plotter
