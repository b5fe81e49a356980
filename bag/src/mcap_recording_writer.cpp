#include "apfm/bag/mcap_recording_writer.h"

#include <cmath>

#include "apfm/bag/recording_messages.h"
#include "apfm/bag/recording_schemas.h"
#include "apfm/error.h"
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

std::uint64_t McapRecordingWriter::stampNs(const Frame& frame, std::size_t index) const {
  const double t_s = frame.time_s.value_or(static_cast<double>(index) * step_time_s_);
  const double ns = std::round(t_s * 1e9);
  // Times before the start (or not numbers) have no stamp of their own: the start.
  if (!(ns > 0.0)) return start_ns_;
  return start_ns_ + static_cast<std::uint64_t>(ns);
}

template <typename Emit>
void McapRecordingWriter::encodeMessages(std::size_t index, const Frame& frame,
                                         const Solution* solution, std::string& message,
                                         Emit emit) const {
  const std::uint64_t stamp = stampNs(frame, index);
  if (frame.scan) {
    encodeLaserScan(message, *frame.scan, stamp, frame.scan->range_max_m.value_or(range_max_m_));
    emit(Topic::kScan, stamp);
  }
  if (solution && frame.scan) {
    encodeFields(message, *frame.scan, *solution, stamp);
  } else {
    encodeFields(message, frame, stamp);
  }
  emit(Topic::kFields, stamp);
  if (frame.pose_world) {
    encodePoseStamped(message, *frame.pose_world, stamp);
    emit(Topic::kPose, stamp);
  }
  // A solved frame is the solution's, which has no command or debug values.
  if (!solution && hasDecision(frame)) {
    encodeDecision(message, frame, stamp);
    emit(Topic::kDecision, stamp);
  }
}

void McapRecordingWriter::openChannels(bool scans, bool poses, bool decisions) {
  if (scans && !scan_channel_) {
    scan_channel_ = mcap_.addChannel(
        "/scan", "cdr", mcap_.addSchema(kLaserScanSchemaName, "ros2msg", kLaserScanDefinition));
  }
  if (poses && !pose_channel_) {
    pose_channel_ = mcap_.addChannel(
        "/apfm/pose", "cdr", mcap_.addSchema(kPoseStampedType, "ros2msg", kPoseStampedDefinition));
  }
  if (decisions && !decision_channel_) {
    decision_channel_ =
        mcap_.addChannel("/apfm/decision", "json",
                         mcap_.addSchema(kDecisionType, "jsonschema", decisionJsonSchema()));
  }
}

void McapRecordingWriter::addFrame(const Frame& frame) {
  openChannels(frame.scan.has_value(), frame.pose_world.has_value(), hasDecision(frame));
  encodeMessages(frames_, frame, nullptr, message_, [&](Topic topic, std::uint64_t stamp) {
    const std::uint16_t channel = topic == Topic::kScan       ? *scan_channel_
                                  : topic == Topic::kPose     ? *pose_channel_
                                  : topic == Topic::kDecision ? *decision_channel_
                                                              : fields_channel_;
    mcap_.addMessage(channel, stamp, stamp, message_);
  });
  ++frames_;
}

void McapRecordingWriter::encodeFrame(McapChunk& chunk, Sequences& sequences, std::size_t index,
                                      const Frame& frame, const Solution* solution,
                                      std::string& message) const {
  if ((frame.scan && !scan_channel_) || (frame.pose_world && !pose_channel_) ||
      (!solution && hasDecision(frame) && !decision_channel_)) {
    throw Error("MCAP recording: frame " + std::to_string(index) +
                " needs a channel that is not open (openChannels)");
  }
  encodeMessages(index, frame, solution, message, [&](Topic topic, std::uint64_t stamp) {
    switch (topic) {
      case Topic::kScan:
        chunk.addMessage(*scan_channel_, sequences.scan++, stamp, stamp, message);
        break;
      case Topic::kFields:
        chunk.addMessage(fields_channel_, sequences.fields++, stamp, stamp, message);
        break;
      case Topic::kPose:
        chunk.addMessage(*pose_channel_, sequences.pose++, stamp, stamp, message);
        break;
      case Topic::kDecision:
        chunk.addMessage(*decision_channel_, sequences.decision++, stamp, stamp, message);
        break;
    }
  });
}

void McapRecordingWriter::addChunk(const McapChunk::Sealed& chunk, std::size_t frames) {
  mcap_.addChunk(chunk);
  frames_ += frames;
}

void McapRecordingWriter::addRawMessage(const std::string& topic, const std::string& type,
                                        const std::string& definition, std::uint64_t log_time_ns,
                                        std::span<const std::byte> cdr) {
  auto channel = raw_channels_.find(topic);
  if (channel == raw_channels_.end()) {
    channel = raw_channels_
                  .emplace(topic, mcap_.addChannel(topic, "cdr",
                                                   mcap_.addSchema(type, "ros2msg", definition)))
                  .first;
  }
  mcap_.addMessage(channel->second, log_time_ns, log_time_ns,
                   std::string_view(reinterpret_cast<const char*>(cdr.data()), cdr.size()));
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
