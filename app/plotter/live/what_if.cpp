#include "what_if.h"

#include <QtConcurrent>
#include <algorithm>
#include <utility>

#include "apfm/error.h"
#include "apfm/run_resolver.h"
#include "changed_frames_strip.h"
#include "frame_series.h"
#include "live_session.h"
#include "panels/forces_panel.h"
#include "run_model.h"

namespace {
// Long enough to merge the edits of a slider drag, short enough to feel immediate.
constexpr int kDebounceMs = 150;
}  // namespace

WhatIf::WhatIf(RunModel* model, ForcesPanel* forces, ChangedFramesStrip* strip, QObject* parent)
    : QObject(parent), model_(model), forces_(forces), strip_(strip) {
  debounce_.setSingleShot(true);
  debounce_.setInterval(kDebounceMs);
  connect(&debounce_, &QTimer::timeout, this, &WhatIf::startResolve);
  connect(&watcher_, &QFutureWatcher<Result>::finished, this, &WhatIf::finishResolve);
  connect(model_, &RunModel::frameChanged, this, &WhatIf::showCurrent);
}

WhatIf::~WhatIf() { watcher_.waitForFinished(); }

void WhatIf::takeRecorded() {
  clear();
  const auto& frames = model_->run().frames;
  if (std::none_of(frames.begin(), frames.end(), [](const apfm::Frame& f) { return f.scan; })) {
    return;
  }
  recorded_ = std::make_shared<const apfm::Run>(model_->run());
}

void WhatIf::clear() {
  debounce_.stop();
  recorded_.reset();
  params_.reset();
  resolved_.reset();
  again_ = false;
  forces_->setComparisonTotal({});
  strip_->setChangedFrames({});
}

void WhatIf::apply(const apfm::Parameters& params) {
  if (!recorded_) return;
  params.validate();
  params_ = params;
  resolved_.reset();
  showCurrent();
  debounce_.start();
}

void WhatIf::showCurrent() {
  if (!recorded_ || !params_) return;
  const int index = model_->currentIndex();
  if (index < 0 || index >= static_cast<int>(recorded_->frames.size())) return;
  const auto at = static_cast<std::size_t>(index);
  if (resolved_ && at < resolved_->frames.size()) {
    forces_->setComparisonTotal(fieldPoints(resolved_->frames[at].total));
    return;
  }
  const apfm::Frame& frame = recorded_->frames[at];
  if (!frame.scan) {
    forces_->setComparisonTotal({});
    return;
  }
  try {
    forces_->setComparisonTotal(fieldPoints(LiveSession::resolveFrame(frame, *params_).total));
  } catch (const apfm::Error&) {
    forces_->setComparisonTotal({});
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
  watcher_.setFuture(QtConcurrent::run([recorded, params, source] {
    Result result;
    try {
      result.run = apfm::resolveRun(*recorded, params, source);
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
  strip_->setChangedFrames(apfm::changedSafeDirections(*recorded_, *result.run));
  resolved_ = std::move(result.run);
  showCurrent();
  emit resolvedRun(QString());
}
