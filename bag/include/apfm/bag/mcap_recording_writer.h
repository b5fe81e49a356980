#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>

#include "apfm/bag/mcap_chunk.h"
#include "apfm/bag/mcap_writer.h"
#include "apfm/run.h"
#include "apfm/solution.h"

namespace apfm::bag {

/// Writes a recording as MCAP, frame by frame (README, "Recordings as MCAP"): `/scan`
/// (sensor_msgs/msg/LaserScan), `/apfm/fields` (apfm_msgs/msg/Fields), `/apfm/pose`
/// (geometry_msgs/msg/PoseStamped) as CDR, the room on `/apfm/room` as a JSON
/// foxglove.SceneUpdate, a frame's velocity command and debug values (when it has them: a DWA's,
/// an exec planner's) on `/apfm/decision` as JSON (apfm.Decision), and at the end the metadata
/// record `apfm` whose `meta` is the JSON text of the recording's meta (with `start_time_ns` when
/// `start_ns` is not 0, so that the clock survives a round trip). Frame time t (seconds) is stamped
/// `start_ns + t * 1e9`; a frame without a time is stamped at its index times the run's step time.
/// Nothing is kept per frame: a run of any length streams through one chunk.
class McapRecordingWriter {
 public:
  /// Opens `path` (atomically: nothing is there until finish()) for a run whose meta is known
  /// so far as `meta` (its room is drawn; its parameters give the default range_max and step
  /// time). Throws apfm::Error.
  McapRecordingWriter(const std::string& path, const std::optional<RecordingMeta>& meta,
                      std::uint64_t start_ns = 0, McapWriter::Options options = {});

  /// Writes the frame's scan, fields, pose and decision (those it has).
  void addFrame(const Frame& frame);

  // Frames encoded on other threads: openChannels, then encodeFrame into chunks (on any
  // thread), sealed there and written in frame order with addChunk.

  /// Per channel, the messages before a frame: the sequence numbers its messages take.
  struct Sequences {
    std::uint32_t scan = 0, fields = 0, pose = 0, decision = 0;
  };
  /// Opens the scan, pose and decision channels (those asked for, unless open) now rather than
  /// at the first frame that has one.
  void openChannels(bool scans, bool poses, bool decisions = false);
  /// What addFrame writes for frame `index` of the run, into `chunk` (`sequences` advances;
  /// `message` is a buffer). With `solution` (of frame.scan), the frame written is the one
  /// frameFromSolution makes, its time and pose kept: resolveFrame's frame, encoded from the
  /// solution without being made. Const and thread-safe once the channels its frames need are
  /// open; throws apfm::Error when one is not.
  void encodeFrame(McapChunk& chunk, Sequences& sequences, std::size_t index, const Frame& frame,
                   const Solution* solution, std::string& message) const;
  /// Writes a chunk of `frames` frames that encodeFrame filled and was sealed.
  void addChunk(const McapChunk::Sealed& chunk, std::size_t frames);
  /// A message as another program sent it (a robot's LaserScan or Odometry as received), on
  /// `topic` (a channel of its own from its first message, CDR, schema `type` with the ros2msg
  /// `definition`), stamped `log_time_ns` (MCAP log and publish time, nanoseconds).
  void addRawMessage(const std::string& topic, const std::string& type,
                     const std::string& definition, std::uint64_t log_time_ns,
                     std::span<const std::byte> cdr);
  /// Writes the metadata record of `meta` (none when it has no value), closes the file and gives
  /// it its path.
  void finish(const std::optional<RecordingMeta>& meta);

  std::size_t frameCount() const { return frames_; }

 private:
  std::uint64_t stampNs(const Frame& frame, std::size_t index) const;
  /// The frame's messages, each encoded into `message` and handed to `emit(channel, stamp)`.
  template <typename Emit>
  void encodeMessages(std::size_t index, const Frame& frame, const Solution* solution,
                      std::string& message, Emit emit) const;

  McapWriter mcap_;
  std::uint64_t start_ns_;
  double range_max_m_;
  double step_time_s_;
  std::uint16_t fields_channel_ = 0;
  // The scan and pose channels appear with their first message: a run without poses has none.
  std::optional<std::uint16_t> scan_channel_, pose_channel_, decision_channel_;
  // The frames' channels: which one each message goes on (encodeMessages).
  enum class Topic { kScan, kFields, kPose, kDecision };
  std::size_t frames_ = 0;
  std::string message_;  ///< the message being encoded (one buffer for all)
  std::map<std::string, std::uint16_t> raw_channels_;  ///< addRawMessage's, by topic
};

/// The JSON text of a recording's meta object, as the JSON recording holds it under `meta`
/// (`start_time_ns` included when given).
std::string recordingMetaJson(const RecordingMeta& meta,
                              std::optional<std::int64_t> start_time_ns = std::nullopt);

/// The MCAP stamp of a run's frame 0 (McapRecordingWriter's `start_ns`): the run's
/// start_time_ns, or 0 for a run without a clock or one before the epoch (MCAP stamps are
/// unsigned).
std::uint64_t mcapStartNs(const Run& run);

/// The whole run as an MCAP recording at `path` (atomically), stamped from the run's
/// start_time_ns (0 when it has none). Throws apfm::Error.
void writeMcapRecording(const std::string& path, const Run& run);

}  // namespace apfm::bag
