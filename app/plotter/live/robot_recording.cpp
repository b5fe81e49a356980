#include "live/robot_recording.h"

#include <cmath>

#include "apfm/bag/mcap_recording_writer.h"
#include "apfm/error.h"
#include "apfm/sim/recorder.h"

namespace apfm::plotter {
namespace {

// Messages before the first scan (odometry) are kept for it up to this many; a robot that sends
// odometry for minutes before its LiDAR starts is not held in memory.
constexpr std::size_t kMaxPendingRaw = 1000;

}  // namespace

RobotRecording::RobotRecording(std::string path, const apfm::Parameters& params)
    : path_(std::move(path)), params_(params), format_(apfm::bag::recordingFormatFor(path_)) {}

RobotRecording::~RobotRecording() = default;

std::string RobotRecording::rawTopic(const std::string& topic) {
  return "/robot" + (topic.empty() || topic.front() != '/' ? "/" + topic : topic);
}

apfm::RecordingMeta RobotRecording::meta() const {
  apfm::RecordingMeta meta;
  meta.parameters = params_;
  meta.room = nullptr;
  return meta;
}

void RobotRecording::addFrame(const apfm::Frame& frame, std::int64_t start_ns) {
  if (!journal_) {
    // A recording started during a session starts at its own first frame: frame 0 at time 0,
    // its clock the frame's stamp.
    offset_s_ = frame.time_s.value_or(0.0);
    const std::int64_t first_ns =
        start_ns + static_cast<std::int64_t>(std::llround(offset_s_ * 1e9));
    start_ns_ = first_ns;
    journal_ = std::make_unique<apfm::sim::Recorder>(params_, nullptr);
    journal_->keepNoFrames();
    journal_->openJournal(path_);
    if (format_ == apfm::bag::RecordingFormat::kMcap) {
      mcap_ = std::make_unique<apfm::bag::McapRecordingWriter>(
          path_, meta(), first_ns > 0 ? static_cast<std::uint64_t>(first_ns) : 0);
    }
    run_.meta = meta();
    run_.start_time_ns = first_ns;
  }
  const apfm::Frame* own = &frame;
  apfm::Frame rebased;
  if (offset_s_ != 0.0 && frame.time_s) {
    rebased = frame;
    rebased.time_s = *frame.time_s - offset_s_;
    own = &rebased;
  }
  journal_->addFrame(*own);
  if (mcap_) {
    mcap_->addFrame(*own);
    for (const PendingRaw& p : pending_) writeRaw(p.topic, p.type, p.definition, p.stamp_ns, p.cdr);
    pending_.clear();
  } else {
    run_.frames.push_back(*own);
  }
  ++frames_;
}

void RobotRecording::addRaw(const std::string& topic, const std::string& type,
                            const std::string& definition, std::int64_t stamp_ns,
                            std::span<const std::byte> cdr) {
  if (format_ != apfm::bag::RecordingFormat::kMcap) return;
  if (!mcap_) {
    if (pending_.size() < kMaxPendingRaw) {
      pending_.push_back(PendingRaw{topic, type, definition, stamp_ns,
                                    std::vector<std::byte>(cdr.begin(), cdr.end())});
    }
    return;
  }
  writeRaw(topic, type, definition, stamp_ns, cdr);
}

void RobotRecording::writeRaw(const std::string& topic, const std::string& type,
                              const std::string& definition, std::int64_t stamp_ns,
                              std::span<const std::byte> cdr) {
  mcap_->addRawMessage(rawTopic(topic), type, definition,
                       stamp_ns > 0 ? static_cast<std::uint64_t>(stamp_ns) : 0, cdr);
}

void RobotRecording::finish() {
  if (frames_ == 0) throw apfm::Error(path_ + ": no frame received, nothing to write");
  if (mcap_) {
    mcap_->finish(meta());
    mcap_.reset();
  } else {
    apfm::bag::writeRecording(path_, run_);
  }
  journal_->discardJournal();
}

void RobotRecording::discard() {
  mcap_.reset();  // its temporary file goes with it
  if (journal_) journal_->discardJournal();
  journal_.reset();
  run_ = apfm::Run{};
  pending_.clear();
  frames_ = 0;
}

}  // namespace apfm::plotter
