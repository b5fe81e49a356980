#include "apfm/sim/recorder.h"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "apfm/bag/mcap_recording_writer.h"
#include "apfm/bag/recording_file.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/parameters_file.h"

namespace apfm::sim {

Recorder::Recorder(const Parameters& params, nlohmann::json room) {
  RecordingMeta meta;
  meta.parameters = params;
  meta.room = std::move(room);
  run_.meta = std::move(meta);
}

Recorder::~Recorder() = default;

std::string Recorder::journalPath(const std::string& output_path) {
  return output_path + ".journal";
}

void Recorder::openJournal(const std::string& output_path) {
  journal_path_ = journalPath(output_path);
  journal_.open(journal_path_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!journal_) {
    throw Error(journal_path_ + ": cannot create the journal: " + std::strerror(errno));
  }
  const nlohmann::json header = {{"format", "apfm-journal"},
                                 {"version", 1},
                                 {"parameters", parametersToJson(*run_.meta->parameters)},
                                 {"room", run_.meta->room}};
  journal_ << header.dump() << '\n' << std::flush;
  if (!journal_) throw Error(journal_path_ + ": cannot write the journal");
}

void Recorder::stream(const std::string& output_path) {
  if (bag::recordingFormatFor(output_path) != bag::RecordingFormat::kMcap) return;
  stream_ = std::make_unique<bag::McapRecordingWriter>(output_path, run_.meta);
  stream_path_ = output_path;
}

void Recorder::addFrame(const Frame& frame) {
  if (stream_) {
    stream_->addFrame(frame);
  } else {
    run_.frames.push_back(frame);
  }
  ++frames_;
  if (!journal_.is_open()) return;
  const double range_max = run_.meta->parameters->range_max;
  // {"forces": ..., "frame": i, "lidar": ...} as dump() writes it, keys sorted, written straight.
  // One buffer for every line: a new string per frame would fault in fresh pages each time.
  std::string& line = line_;
  line.assign("{\"forces\":");
  appendFrameJson(line, frame);
  line += ",\"frame\":" + std::to_string(frames_ - 1) + ",\"lidar\":";
  if (frame.scan) {
    appendLidarJson(line, *frame.scan, frame.scan->range_max_m.value_or(range_max));
  } else {
    line += "null";
  }
  line += "}\n";
  journal_ << line << std::flush;
  if (!journal_) throw Error(journal_path_ + ": cannot write the journal");
}

void Recorder::finish(const std::string& status, const Pose2D& final_pose_world) {
  run_.meta->status = status;
  run_.meta->final_pose = final_pose_world;
}

void Recorder::write(const std::string& output_path) {
  if (stream_ && output_path != stream_path_) {
    throw Error(output_path + ": this recording streams to " + stream_path_);
  }
  if (stream_) {
    // The writer is spent whatever happens: a failed close leaves no file to finish.
    const std::unique_ptr<bag::McapRecordingWriter> stream = std::move(stream_);
    stream->finish(run_.meta);
  } else {
    bag::writeRecording(output_path, run_);
  }
  if (journal_.is_open()) {
    journal_.close();
    std::error_code ignored;
    std::filesystem::remove(journal_path_, ignored);
  }
}

}  // namespace apfm::sim
