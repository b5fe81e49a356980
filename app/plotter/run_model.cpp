#include "run_model.h"

#include <QFileInfo>
#include <algorithm>
#include <cmath>
#include <utility>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/sim/navigation_status.h"
#include "frame_matching.h"
#include "theme.h"

namespace apfm::plotter {

namespace {

// Frames appended (a live run) are reserved first for a short session, then for hours (an
// hour at 40 Hz): see appendFrame.
constexpr std::size_t kFirstReserve = 1024;
constexpr std::size_t kFarReserve = std::size_t{1} << 18;

}  // namespace

RunModel::RunModel(QObject* parent) : QObject(parent) {}

void RunModel::setRun(apfm::Run run, const QString& source) {
  RunSummary summary = summarizeRun(run);
  setRun(std::move(run), source, std::move(summary));
}

void RunModel::setRun(apfm::Run run, const QString& source, RunSummary summary) {
  run_ = std::move(run);
  source_ = source;
  params_ = summary.params;
  params_from_run_ = summary.params_from_run;
  makePlanner();
  extents_ = summary.extents;
  facts_ = std::move(summary.facts);
  index_ = run_.frames.empty() ? -1 : 0;
  convertCurrent();
  name_ = QFileInfo(source).fileName();
  compared_.clear();
  emit runChanged();
  emit frameChanged(index_);
}

void RunModel::appendFrame(apfm::Frame frame, bool float_scan) {
  if (float_scan && frame.scan && run_.scans.size() == run_.frames.size()) {
    // Chunks of just under 4 MiB: an hour of scans is never moved nor held twice, and each
    // chunk is plain memory. At 4 MiB the store would ask for transparent huge pages, whose
    // first touch (the kernel zeroing, or compacting to find, 2 MiB at once) stalled the GUI
    // thread for milliseconds in the middle of a frame.
    constexpr std::size_t kLiveChunkReadings =
        apfm::LargePageAllocator<float>::kLargeBytes / sizeof(float) - 1024;
    if (run_.scans.empty()) run_.scans.setChunkReadings(kLiveChunkReadings);
    const apfm::Scan& scan = *frame.scan;
    readings_.assign(scan.ranges_m.begin(), scan.ranges_m.end());
    run_.scans.append(scan.angle_min_rad, scan.increment_rad, scan.range_max_m, readings_);
    frame.scan.reset();
  }
  // A growing array holds itself twice while it moves to a larger one: for an hour's frames
  // and facts that was the session's peak memory. Reserved far ahead instead: a page is only
  // resident once a frame is written to it, so what is not reached costs address space only.
  if (run_.frames.size() == run_.frames.capacity()) {
    const std::size_t size = run_.frames.size();
    run_.frames.reserve(size < kFirstReserve ? kFirstReserve
                        : size < kFarReserve ? kFarReserve
                                             : 2 * size);
  }
  if (facts_.frames.capacity() < run_.frames.capacity()) {
    facts_.frames.reserve(run_.frames.capacity());
  }
  run_.frames.push_back(std::move(frame));
  extendRunFacts(facts_, run_, params_, params_from_run_, factsOptions());
  extents_.include(facts_.frames.back());
  if (run_.frames.size() <= 64) extents_.median_step_s = medianStepS(run_);
  emit framesAppended(frameCount());
  if (index_ < 0) setCurrentIndex(0);
}

void RunModel::setFramePose(int index, std::optional<apfm::Pose2D> pose) {
  if (index < 0 || index >= frameCount()) return;
  const auto at = static_cast<std::size_t>(index);
  run_.frames[at].pose_world = pose;
  if (at < facts_.frames.size()) facts_.frames[at].has_pose = pose.has_value();
  if (pose) extents_.has_poses = true;
  if (index == index_ && run_.isStored(at)) expanded_.pose_world = pose;
}

void RunModel::replaceFrame(int index, apfm::Frame frame) {
  if (index < 0 || index >= frameCount()) return;
  const auto at = static_cast<std::size_t>(index);
  run_.frames[at] = std::move(frame);
  refreshFrameFacts(facts_, run_, at, params_, params_from_run_, factsOptions());
  // The axes only grow: they stay still while the user re-solves frame after frame.
  extents_.include(facts_.frames[at]);
  if (index == index_) refreshCurrent();
}

void RunModel::setParameters(const apfm::Parameters& params) {
  params_ = params;
  params_from_run_ = true;
  makePlanner();
  refreshCurrent();
}

void RunModel::clear() { setRun(apfm::Run{}, QString()); }

const apfm::Frame* RunModel::currentFrame() const {
  if (index_ < 0) return nullptr;
  const auto at = static_cast<std::size_t>(index_);
  return run_.isStored(at) ? &expanded_ : &run_.frames[at];
}

void RunModel::convertCurrent() {
  series_ = index_ < 0 ? FrameSeries{}
                       : shownFrameSeries(run_.frameAt(static_cast<std::size_t>(index_), expanded_),
                                          params_, planner_.get());
}

double RunModel::rangeMaxM() const {
  const apfm::Frame* frame = currentFrame();
  return frame ? effectiveRangeMax(*frame, params_, params_from_run_) : params_.range_max;
}

QString RunModel::frameText(int index) const {
  return QStringLiteral("%1 / %2").arg(index).arg(std::max(0, frameCount() - 1));
}

QString RunModel::statusText() const {
  return run_.meta ? statusText(run_.meta->status) : QString();
}

QString RunModel::statusText(const std::string& status) {
  // The simulator's one wording, which the live controls and messages use too.
  return QString::fromStdString(apfm::sim::statusLabel(status));
}

void RunModel::setCurrentIndex(int index) {
  if (run_.frames.empty()) return;
  const int clamped = std::clamp(index, 0, frameCount() - 1);
  if (clamped == index_) return;
  index_ = clamped;
  convertCurrent();
  matchComparisons();
  emit frameChanged(index_);
}

void RunModel::refreshCurrent() {
  if (index_ < 0) return;
  convertCurrent();
  matchComparisons();
  emit frameChanged(index_);
}

void RunModel::makePlanner() {
  try {
    planner_ = apfm::makePlanner(params_);
  } catch (const apfm::Error&) {
    planner_.reset();
  }
}

FactsOptions RunModel::factsOptions() const {
  FactsOptions options;
  options.planner = planner_.get();
  return options;
}

void RunModel::addComparison(apfm::Run run, const QString& name) {
  if (isEmpty()) return;
  RunSummary summary = summarizeRun(run);
  addComparison(std::move(run), name, std::move(summary));
}

void RunModel::addComparison(apfm::Run run, const QString& name, RunSummary summary) {
  if (isEmpty()) return;
  ComparedRun compared;
  compared.by_index = sharesScans(run_, run);
  compared.params_from_run = summary.params_from_run;
  compared.params = summary.params;
  compared.run = std::move(run);
  compared.name = name;
  compared.max_magnitude = summary.extents.max_magnitude;
  compared.facts = std::move(summary.facts);
  try {
    compared.planner = apfm::makePlanner(compared.params);
  } catch (const apfm::Error&) {
    // Invalid parameters (a hand-edited recording): its frames show what they hold.
  }
  compared_.push_back(std::move(compared));
  emitComparisonChanged();
}

void RunModel::setWhatIf(std::optional<apfm::Run> run, const QString& name) {
  const auto old = std::find_if(compared_.begin(), compared_.end(),
                                [](const ComparedRun& c) { return c.what_if; });
  if (!run) {
    if (old == compared_.end()) return;
    compared_.erase(old);
    emitComparisonChanged();
    return;
  }
  ComparedRun compared;
  compared.what_if = true;
  compared.by_index = true;
  compared.params_from_run = run->meta && run->meta->parameters;
  compared.params = compared.params_from_run ? *run->meta->parameters : params_;
  compared.run = std::move(*run);
  compared.name = name;
  // Its frames hold their fields: each one's largest value is in its facts.
  compared.facts = runFacts(compared.run, compared.params, compared.params_from_run);
  for (const FrameFacts& f : compared.facts.frames) {
    compared.max_magnitude = std::max(compared.max_magnitude, f.field_peak);
  }
  if (old == compared_.end()) {
    compared_.push_back(std::move(compared));
  } else {
    *old = std::move(compared);
  }
  emitComparisonChanged();
}

void RunModel::replaceWhatIfFrame(int index, apfm::Frame frame) {
  for (ComparedRun& compared : compared_) {
    if (!compared.what_if || index < 0 || index >= static_cast<int>(compared.run.frames.size())) {
      continue;
    }
    const auto at = static_cast<std::size_t>(index);
    compared.run.frames[at] = std::move(frame);
    refreshFrameFacts(compared.facts, compared.run, at, compared.params, compared.params_from_run);
    compared.max_magnitude = std::max(compared.max_magnitude, compared.facts.frames[at].field_peak);
    emitComparisonChanged();
    return;
  }
}

void RunModel::removeComparison(int position) {
  if (position < 0 || position >= static_cast<int>(compared_.size())) return;
  compared_.erase(compared_.begin() + position);
  emitComparisonChanged();
}

const ComparedRun* RunModel::whatIf() const {
  for (const ComparedRun& compared : compared_) {
    if (compared.what_if) return &compared;
  }
  return nullptr;
}

QString RunModel::runName(int run) const {
  if (run == 0) return name_.isEmpty() ? tr("run") : name_;
  return run > 0 && run < runCount() ? compared_[static_cast<std::size_t>(run - 1)].name
                                     : QString();
}

void RunModel::setRunName(int run, const QString& name) {
  if (run < 0 || run >= runCount() || name.isEmpty() || name == runName(run)) return;
  if (run == 0) {
    name_ = name;
  } else {
    compared_[static_cast<std::size_t>(run - 1)].name = name;
  }
  emitComparisonChanged();
}

QColor RunModel::runColour(int run) const { return Theme::runColour(run); }

void RunModel::matchComparisons() {
  for (std::size_t i = 0; i < compared_.size(); ++i) {
    ComparedRun& compared = compared_[i];
    compared.colour = Theme::runColour(static_cast<int>(i) + 1);
    const int matched = matchFrame(run_, index_, compared.run, compared.by_index);
    compared.matched = matched;
    apfm::Frame scratch;
    compared.series =
        matched < 0
            ? FrameSeries{}
            : shownFrameSeries(compared.run.frameAt(static_cast<std::size_t>(matched), scratch),
                               compared.params, compared.planner.get());
  }
}

void RunModel::emitComparisonChanged() {
  matchComparisons();
  emit comparisonChanged();
  emit frameChanged(index_);
}

}  // namespace apfm::plotter
