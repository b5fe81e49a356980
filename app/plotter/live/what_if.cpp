#include "what_if.h"

#include <QtConcurrent>
#include <algorithm>
#include <utility>

#include "apfm/error.h"
#include "apfm/run_resolver.h"
#include "background_pool.h"
#include "changed_frames_strip.h"
#include "run_facts.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {
// Long enough to merge the edits of a slider drag, short enough to feel immediate.
constexpr int kDebounceMs = 150;
}  // namespace

WhatIf::WhatIf(RunModel* model, ChangedFramesStrip* strip, QObject* parent)
    : QObject(parent), model_(model), strip_(strip) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, &WhatIf::startResolve);
  connect(&watcher_, &QFutureWatcher<Result>::finished, this, &WhatIf::finishResolve);
  connect(model_, &RunModel::frameChanged, this, &WhatIf::showCurrent);
}

WhatIf::~WhatIf() { watcher_.waitForFinished(); }

void WhatIf::takeRecorded() {
  clear();
  const apfm::Run& run = model_->run();
  has_recorded_ = !run.scans.empty() || std::any_of(run.frames.begin(), run.frames.end(),
                                                    [](const apfm::Frame& f) { return f.scan; });
}

void WhatIf::clear() {
  debounce_.stop();
  has_recorded_ = false;
  recorded_.reset();
  params_.reset();
  resolved_ = false;
  solved_.clear();
  again_ = false;
  model_->setWhatIf(std::nullopt, QString());
  strip_->setChangedFrames({});
}

void WhatIf::apply(const apfm::Parameters& params) {
  if (!has_recorded_) return;
  params.validate();
  if (!recorded_) recorded_ = std::make_shared<const apfm::Run>(model_->run());
  params_ = params;
  resolved_ = false;
  solved_.clear();
  // Until the whole run is re-solved the compared run is the recording with each frame
  // re-solved as it is shown.
  apfm::Run preview = *recorded_;
  // The panels read a compared run's frames directly: its scans as doubles in the frames.
  preview.expandScans();
  // As resolveRun makes its result: the recording's meta with the new parameters.
  if (!preview.meta) preview.meta = apfm::RecordingMeta{};
  preview.meta->parameters = params;
  // Re-solved scans drove nowhere: the recording's end is not theirs.
  preview.meta->status.clear();
  model_->setWhatIf(std::move(preview), runName());
  showCurrent();
  debounce_.start();
}

std::vector<std::size_t> WhatIf::changedFrames(const apfm::Run& resolved) const {
  // A frame that records no safe direction (a bag's: the window solves it as it is shown) is
  // compared with the direction the window shows for it, the main run's facts: against the
  // recording alone every such frame would count as changed, even with the same parameters.
  const std::vector<FrameFacts>& shown = model_->facts().frames;
  return apfm::changedSafeDirections(
      *recorded_, resolved, params_ ? params_->goal_deg : 0.0,
      [&](std::size_t i) { return i < shown.size() ? shown[i].safe_angle_deg : std::nullopt; });
}

const apfm::Run* WhatIf::resolved() const {
  const ComparedRun* shown = resolved_ ? model_->whatIf() : nullptr;
  return shown ? &shown->run : nullptr;
}

QString WhatIf::runName() const {
  if (!params_) return tr("what-if");
  const apfm::Parameters recorded = recorded_ && recorded_->meta && recorded_->meta->parameters
                                        ? *recorded_->meta->parameters
                                        : apfm::Parameters{};
  if (params_->kernel != recorded.kernel) {
    return tr("what-if: %1").arg(QString::fromStdString(params_->kernel));
  }
  return tr("what-if");
}

void WhatIf::showCurrent() {
  if (!recorded_ || !params_) return;
  const int index = model_->currentIndex();
  if (index < 0 || index >= static_cast<int>(recorded_->frames.size())) return;
  const auto at = static_cast<std::size_t>(index);
  if (resolved_) return;  // the model has the whole re-solved run
  apfm::Frame scratch;
  const apfm::Frame& frame = recorded_->frameAt(at, scratch);
  const ComparedRun* shown = model_->whatIf();
  if (!frame.scan || !shown || at >= shown->run.frames.size() || solved_.count(at)) return;
  try {
    solved_.insert(at);
    // The same path as the whole run's (resolveRun): a method without fields decides the frame
    // from its recorded pose, scan and motion.
    model_->replaceWhatIfFrame(index, apfm::resolveRunFrame(*recorded_, at, *params_));
  } catch (const apfm::Error&) {
    // The recorded frame stays in the compared run; the whole-run re-solve reports the error.
  }
}

void WhatIf::startResolve() {
  if (!recorded_ || !params_) return;
  if (watcher_.isRunning()) {
    again_ = true;  // the newest parameters are re-solved once this one is in
    return;
  }
  std::shared_ptr<const apfm::Run> recorded = recorded_;
  const apfm::Parameters params = *params_;
  const std::string source = model_->source().toStdString();
  watcher_.setFuture(QtConcurrent::run(backgroundPool(), [recorded, params, source] {
    Result result;
    try {
      result.run = std::make_shared<apfm::Run>(apfm::resolveRun(*recorded, params, source));
    } catch (const apfm::Error& error) {
      result.error = error.what();
    }
    return result;
  }));
}

void WhatIf::finishResolve() {
  Result result = watcher_.result();
  if (again_) {
    again_ = false;
    startResolve();
    return;
  }
  if (!recorded_) return;  // cleared while it ran
  if (!result.run) {
    emit resolvedRun(QString::fromStdString(result.error));
    return;
  }
  strip_->setChangedFrames(changedFrames(*result.run));
  result.run->meta->status.clear();
  resolved_ = true;
  // Moved into the model: the only copy kept (the future's result is left empty).
  model_->setWhatIf(std::move(*result.run), runName());
  emit resolvedRun(QString());
}

}  // namespace apfm::plotter
