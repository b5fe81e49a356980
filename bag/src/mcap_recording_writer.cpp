#include "apfm/bag/mcap_recording_writer.h"

#include <cmath>

#include "apfm/bag/recording_messages.h"
#include "apfm/bag/recording_schemas.h"
#include "apfm/forces_file.h"

namespace apfm::bag {
namespace {

McapWriter::Options withLibrary(McapWriter::Options options) {
  options.profile = "ros2";
  options.library = std::string("apfm-plotter ") + APFM_VERSION;
  return options;
}

}  // namespace

std::string recordingMetaJson(const RecordingMeta& meta,
                              std::optional<std::int64_t> start_time_ns) {
  // runToJson is the one place that lays out `meta`; the frames it would write are none here.
  Run meta_only;
  meta_only.meta = meta;
  meta_only.start_time_ns = start_time_ns;
  return runToJson(meta_only).at("meta").dump();
}

McapRecordingWriter::McapRecordingWriter(const std::string& path,
                                         const std::optional<RecordingMeta>& meta,
                                         std::uint64_t start_ns, McapWriter::Options options)
    : mcap_(path, withLibrary(std::move(options))), start_ns_(start_ns) {
  const Parameters params = meta && meta->parameters ? *meta->parameters : Parameters{};
  range_max_m_ = params.range_max;
  step_time_s_ = params.step_time;

  fields_channel_ = mcap_.addChannel("/apfm/fields", "cdr",
                                     mcap_.addSchema(kFieldsType, "ros2msg", kFieldsDefinition));
  if (meta && !meta->room.is_null()) {
    const auto room_schema =
        mcap_.addSchema(kSceneUpdateType, "jsonschema", sceneUpdateJsonSchema());
    const auto room_channel = mcap_.addChannel("/apfm/room", "json", room_schema);
    mcap_.addMessage(room_channel, start_ns_, start_ns_, sceneUpdateJson(meta->room, start_ns_));
  }
}

std::uint64_t McapRecordingWriter::stampNs(const Frame& frame) const {
  const double t_s = frame.time_s.value_or(static_cast<double>(frames_) * step_time_s_);
  const double ns = std::round(t_s * 1e9);
  // Times before the start (or not numbers) have no stamp of their own: the start.
  if (!(ns > 0.0)) return start_ns_;
  return start_ns_ + static_cast<std::uint64_t>(ns);
}

void McapRecordingWriter::addFrame(const Frame& frame) {
  const std::uint64_t stamp = stampNs(frame);
  if (frame.scan) {
    if (!scan_channel_) {
      scan_channel_ = mcap_.addChannel(
          "/scan", "cdr", mcap_.addSchema(kLaserScanSchemaName, "ros2msg", kLaserScanDefinition));
    }
    encodeLaserScan(message_, *frame.scan, stamp, frame.scan->range_max_m.value_or(range_max_m_));
    mcap_.addMessage(*scan_channel_, stamp, stamp, message_);
  }
  encodeFields(message_, frame, stamp);
  mcap_.addMessage(fields_channel_, stamp, stamp, message_);
  if (frame.pose_world) {
    if (!pose_channel_) {
      pose_channel_ =
          mcap_.addChannel("/apfm/pose", "cdr",
                           mcap_.addSchema(kPoseStampedType, "ros2msg", kPoseStampedDefinition));
    }
    encodePoseStamped(message_, *frame.pose_world, stamp);
    mcap_.addMessage(*pose_channel_, stamp, stamp, message_);
  }
  ++frames_;
}

void McapRecordingWriter::finish(const std::optional<RecordingMeta>& meta) {
  if (meta) {
    std::optional<std::int64_t> start;
    if (start_ns_ != 0) start = static_cast<std::int64_t>(start_ns_);
    mcap_.addMetadata("apfm", {{"meta", recordingMetaJson(*meta, start)}});
  }
  mcap_.close();
}

std::uint64_t mcapStartNs(const Run& run) {
  return run.start_time_ns && *run.start_time_ns > 0
             ? static_cast<std::uint64_t>(*run.start_time_ns)
             : 0;
}

void writeMcapRecording(const std::string& path, const Run& run) {
  McapRecordingWriter writer(path, run.meta, mcapStartNs(run));
  for (const Frame& frame : run.frames) writer.addFrame(frame);
  writer.finish(run.meta);
}

}  // namespace apfm::bag
