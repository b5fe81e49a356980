#include "live_session.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <utility>

#include "apfm/error.h"
#include "apfm/json_path.h"
#include "apfm/method_registry.h"
#include "apfm/planner.h"
#include "apfm/run.h"
#include "apfm/run_resolver.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/room_loader.h"
#include "apfm/solution.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {
// A slice of "as fast as it goes" stops after this long, well under a 60 Hz frame, so input and
// repaints keep flowing between slices.
constexpr qint64 kSliceBudgetMs = 8;
// Room files are small; a bigger JSON is a forces file and is not parsed here.
constexpr qint64 kMaxRoomFileBytes = 4 * 1024 * 1024;
}  // namespace

LiveSession::LiveSession(RunModel* model, QObject* parent) : QObject(parent), model_(model) {
  connect(&timer_, &QTimer::timeout, this, &LiveSession::runSlice);
}

LiveSession::~LiveSession() { closeJournal(true); }

bool LiveSession::isRoomFile(const QString& path) {
  if (apfm::sim::isWorldFile(path.toStdString())) return true;
  const QFileInfo info(path);
  if (!info.isFile() || info.size() > kMaxRoomFileBytes) return false;
  std::ifstream in(path.toStdString(), std::ios::binary);
  const nlohmann::json doc = nlohmann::json::parse(in, nullptr, false);
  return doc.is_object() && doc.contains("obstacles") && !doc.contains("forces");
}

QString LiveSession::journalDir() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/journals");
}

void LiveSession::start(apfm::sim::Room room, const apfm::Parameters& params, const QString& name) {
  auto navigator = std::make_unique<apfm::sim::Navigator>(room, params);  // validates params
  pause();
  closeJournal(true);
  room_ = std::move(room);
  params_ = params;
  name_ = name;
  navigator_ = std::move(navigator);
  next_room_.reset();
  frames_.clear();
  time_offset_s_ = 0.0;
  apfm::Run run;
  run.meta = apfm::RecordingMeta{};
  run.meta->parameters = params_;
  run.meta->room = apfm::sim::roomToJson(room_);
  model_->setRun(std::move(run), name_);
  journal_failed_ = false;  // the journal starts with the first step (stepOnce)
  emit started();
}

void LiveSession::open(const QString& path, const apfm::Parameters& params,
                       const QStringList& model_paths, std::optional<apfm::Pose2D> start_world) {
  std::vector<std::string> folders;
  for (const QString& folder : model_paths) folders.push_back(folder.toStdString());
  apfm::sim::Room room = apfm::sim::loadRoom(path.toStdString(), params, "", nullptr, folders);
  if (start_world) room.setStart(*start_world);
  apfm::sim::validateRoom(room, apfm::JsonPath(path.toStdString()));
  start(std::move(room), params, path);
}

void LiveSession::stop() {
  pause();
  closeJournal(true);
  if (!navigator_) return;
  navigator_.reset();
  emit stopped();
}

apfm::sim::NavigationStatus LiveSession::status() const {
  return navigator_ ? navigator_->status() : apfm::sim::NavigationStatus::kRunning;
}

void LiveSession::setParameters(const apfm::Parameters& params) {
  params.validate();
  if (navigator_ && !navigator_->finished() && !frames_.empty()) {
    apfm::sim::Room here = room_;
    here.setStart(navigator_->pose());
    apfm::Parameters rest = params;
    rest.max_steps = std::max(1, params.max_steps - static_cast<int>(frames_.size()));
    auto navigator = std::make_unique<apfm::sim::Navigator>(std::move(here), rest);
    time_offset_s_ = frames_.back().time_s.value_or(0.0) + params_.step_time;
    navigator_ = std::move(navigator);
  }
  params_ = params;
}

apfm::Frame LiveSession::resolveFrame(const apfm::Frame& frame, const apfm::Parameters& params) {
  if (!frame.scan) throw apfm::Error("frame: no scan to re-solve");
  params.validate();
  if (apfm::methodByName(apfm::methodWord(params)).fields == nullptr) {
    // A method without fields answers the frame's scan as a first step would; an exec planner
    // is asked by the run only (one process a run), so its frame stays as it answered.
    if (params.method == "exec") return frame;
    apfm::Frame out =
        apfm::planScanFrame(*frame.scan, params, frame.pose_world.value_or(apfm::Pose2D{}));
    out.time_s = frame.time_s;
    out.pose_world = frame.pose_world;
    return out;
  }
  apfm::Solution solution;
  return apfm::resolveFrame(frame, *apfm::makePlanner(params), solution);
}

void LiveSession::saveRecording(const QString& path) {
  if (!navigator_) throw apfm::Error(path.toStdString() + ": no live run to save");
  apfm::sim::Recorder recorder(params_, apfm::sim::roomToJson(room_));
  for (const apfm::Frame& frame : frames_) recorder.addFrame(frame);
  if (navigator_->finished()) {
    recorder.finish(std::string(apfm::sim::statusName(navigator_->status())), navigator_->pose());
  }
  recorder.write(path.toStdString());
  // Saved: the journal has nothing the file lacks. A next step starts a new one.
  closeJournal(true);
}

void LiveSession::setRate(double steps_per_s) {
  rate_ = steps_per_s > 0.0 ? steps_per_s : 0.0;
  if (timer_.isActive()) timer_.start(rate_ > 0.0 ? static_cast<int>(1000.0 / rate_) : 0);
}

bool LiveSession::step() {
  const bool more = stepOnce();
  if (navigator_) model_->setCurrentIndex(model_->frameCount() - 1);
  return more;
}

void LiveSession::run() {
  if (!navigator_ || navigator_->finished() || timer_.isActive()) return;
  timer_.start(rate_ > 0.0 ? static_cast<int>(1000.0 / rate_) : 0);
  emit runningChanged(true);
}

void LiveSession::pause() {
  if (!timer_.isActive()) return;
  timer_.stop();
  emit runningChanged(false);
}

void LiveSession::reset() {
  if (!navigator_) return;
  start(next_room_.value_or(room_), params_, name_);
}

void LiveSession::setRoom(apfm::sim::Room room) {
  if (!navigator_) throw apfm::Error("room: no live session");
  apfm::sim::validateRoom(room, apfm::JsonPath("room"));
  next_room_ = std::move(room);
  if (frames_.empty()) reset();
}

void LiveSession::runSlice() {
  // Whether the user watches the newest frame decides if the view follows the run.
  const bool follow = model_->currentIndex() >= model_->frameCount() - 1;
  QElapsedTimer clock;
  clock.start();
  bool more = stepOnce();
  while (more && rate_ <= 0.0 && clock.elapsed() < kSliceBudgetMs) more = stepOnce();
  if (follow) model_->setCurrentIndex(model_->frameCount() - 1);
  if (!more) pause();
}

bool LiveSession::stepOnce() {
  if (!navigator_ || navigator_->finished()) return false;
  const std::size_t before = navigator_->frames().size();
  const bool more = navigator_->step();
  if (navigator_->frames().size() > before) {
    apfm::Frame frame = navigator_->frames().back();
    if (frame.time_s) *frame.time_s += time_offset_s_;
    if (!recorder_ && !journal_failed_) openJournal();
    if (recorder_) {
      try {
        recorder_->addFrame(frame);
      } catch (const apfm::Error& error) {
        recorder_.reset();
        journal_path_.clear();
        journal_failed_ = true;
        emit warning(tr("Journal stopped: %1").arg(QString::fromUtf8(error.what())));
      }
    }
    frames_.push_back(frame);
    model_->appendFrame(std::move(frame));
  }
  if (!more) {
    const QString status =
        QString::fromStdString(std::string(apfm::sim::statusName(navigator_->status())));
    // An ended run is whole in the window; only a run cut short needs its journal.
    closeJournal(true);
    emit ended(status);
  }
  return more;
}

void LiveSession::openJournal() {
  const QString dir = journalDir();
  if (!QDir().mkpath(dir)) {
    journal_failed_ = true;
    emit warning(tr("Cannot create %1: the live run is not journalled").arg(dir));
    return;
  }
  // The pid keeps two plotters started in the same millisecond apart.
  const QString output =
      dir + QStringLiteral("/live-%1-%2.json")
                .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-hhmmsszzz")))
                .arg(QCoreApplication::applicationPid());
  try {
    auto recorder = std::make_unique<apfm::sim::Recorder>(params_, apfm::sim::roomToJson(room_));
    for (const apfm::Frame& frame : frames_) recorder->addFrame(frame);
    recorder->openJournal(output.toStdString());
    recorder->keepNoFrames();  // frames_ has them; saveRecording writes from there
    recorder_ = std::move(recorder);
    journal_path_ = QString::fromStdString(apfm::sim::Recorder::journalPath(output.toStdString()));
  } catch (const apfm::Error& error) {
    journal_failed_ = true;
    emit warning(tr("The live run is not journalled: %1").arg(QString::fromUtf8(error.what())));
  }
}

void LiveSession::closeJournal(bool remove) {
  // Removed while still owned, so that no other plotter takes it in between.
  if (recorder_ && remove) recorder_->discardJournal();
  recorder_.reset();
  journal_path_.clear();
}

}  // namespace apfm::plotter
