#pragma once

#include <QObject>
#include <QString>
#include <memory>

#include "apfm/parameters.h"
#include "apfm/planner.h"
#include "apfm/run.h"
#include "apfm/solution.h"
#include "frame_series.h"

/// Figures over the whole run, for axes that stay still while the user scrubs.
struct RunExtents {
  double max_magnitude = 0.0;  ///< largest field value of any frame
  double max_range_m = 0.0;    ///< largest finite scan reading, capped at the range
  double median_step_s = 0.0;  ///< typical time between scans (0 when the run has no times)
  bool has_scans = false;
  bool has_poses = false;
};

/// The one place the plotter keeps a run: the frames, the current frame, and that frame converted
/// to Qt types. Frames that have a scan but no fields (a ROS 2 bag's) are solved with the
/// parameters when shown: a scan solves in microseconds, while keeping the fields of a long bag
/// would take ten times its scans' memory. Panels observe it and never hold frames of their own.
/// Replay (setRun) and a live simulation (appendFrame) fill the same model, so both show on the
/// same screen.
class RunModel : public QObject {
  Q_OBJECT

 public:
  explicit RunModel(QObject* parent = nullptr);

  /// Replaces the run (moved in); the current frame becomes frame 0. `source` is the file path
  /// or a name for a live run.
  void setRun(apfm::Run run, const QString& source);
  /// Adds one frame at the end (a live session's newest step) without moving the current frame.
  void appendFrame(apfm::Frame frame);
  void clear();
  /// Replaces frame `index` (e.g. re-solved with other parameters); shown again when current.
  void replaceFrame(int index, apfm::Frame frame);
  /// The parameters the panels draw with (threshold, range), e.g. while the user edits them;
  /// the frames stay as they are.
  void setParameters(const apfm::Parameters& params);

  const apfm::Run& run() const { return run_; }
  const QString& source() const { return source_; }
  bool isEmpty() const { return run_.frames.empty(); }
  int frameCount() const { return static_cast<int>(run_.frames.size()); }
  /// -1 when the model is empty.
  int currentIndex() const { return index_; }
  /// Null when the model is empty.
  const apfm::Frame* currentFrame() const;
  /// The current frame as the panels draw it (empty series when the model is empty).
  const FrameSeries& currentSeries() const { return series_; }
  const RunExtents& extents() const { return extents_; }

  /// The run's parameters (meta.parameters), or the defaults for files that carry none.
  const apfm::Parameters& parameters() const { return params_; }
  bool hasRunParameters() const { return params_from_run_; }
  /// The obstacle threshold the scan plot draws (metres).
  double thresholdM() const { return params_.threshold; }
  /// The range readings are cleaned against for the current frame (metres).
  double rangeMaxM() const;

 public slots:
  /// Moves to frame `index`, clamped into the run; emits frameChanged when it changes.
  void setCurrentIndex(int index);
  /// Converts the current frame again (after its data changed in place, e.g. re-solved).
  void refreshCurrent();

 signals:
  /// A new run replaced the old one (or the model was cleared); frameChanged follows.
  void runChanged();
  void frameChanged(int index);
  /// Frames were appended; `count` is the new frame count.
  void framesAppended(int count);

 private:
  void includeInExtents(const apfm::Frame& frame);
  void computeMedianStep();
  /// The planner of params_ for frames without fields (null when the parameters are invalid).
  void makePlanner();
  FrameSeries seriesOf(const apfm::Frame& frame) const;

  apfm::Run run_;
  QString source_;
  apfm::Parameters params_;
  bool params_from_run_ = false;
  int index_ = -1;
  FrameSeries series_;
  RunExtents extents_;
  std::unique_ptr<apfm::Planner> planner_;
  apfm::Solution scratch_;  // reused while the extents of unsolved frames are measured
};
