#pragma once

#include <QColor>
#include <QObject>
#include <QString>
#include <memory>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/planner.h"
#include "apfm/run.h"
#include "apfm/solution.h"
#include "compared_run.h"
#include "frame_series.h"
#include "run_facts.h"
#include "run_summary.h"

namespace apfm::plotter {

/// The one place the plotter keeps a run: the frames, the current frame, and that frame converted
/// to Qt types. Frames that have a scan but no fields (a ROS 2 bag's) are solved with the
/// parameters when shown: a scan solves in microseconds, while keeping the fields of a long bag
/// would take ten times its scans' memory. Panels observe it and never hold frames of their own.
/// Replay (setRun) and a live simulation (appendFrame) fill the same model, so both show on the
/// same screen. Other runs can be compared with the main one (addComparison, the what-if's
/// setWhatIf): they share its timeline, each showing the frame that matches the current one
/// (frame_matching.h). Runs are numbered 0 (the main run) to runCount() - 1 wherever they are
/// listed.
class RunModel : public QObject {
  Q_OBJECT

 public:
  explicit RunModel(QObject* parent = nullptr);

  /// Replaces the run (moved in); the current frame becomes frame 0. `source` is the file path
  /// or a name for a live run. Measures the run (summarizeRun) on this thread.
  void setRun(apfm::Run run, const QString& source);
  /// The same with the run already measured, off the GUI thread (RunLoader): `summary` must be
  /// summarizeRun(run)'s.
  void setRun(apfm::Run run, const QString& source, RunSummary summary);
  /// Adds one frame at the end (a live session's newest step) without moving the current frame.
  /// With `float_scan` (its readings came as float32: a robot's LaserScan) the frame's scan is
  /// kept in run().scans, float32 in chunks, as a bag's are (half the memory of doubles, nothing
  /// lost), whenever every frame before it is kept there too.
  void appendFrame(apfm::Frame frame, bool float_scan = false);
  void clear();
  /// Gives frame `index` its pose (a robot's, once the odometry after its scan came). Nothing
  /// is redrawn: the panels take it with the next frame shown or appended.
  void setFramePose(int index, std::optional<apfm::Pose2D> pose);
  /// Replaces frame `index` (e.g. re-solved with other parameters); shown again when current.
  void replaceFrame(int index, apfm::Frame frame);
  /// The parameters the panels draw with (threshold, range), e.g. while the user edits them;
  /// the frames stay as they are.
  void setParameters(const apfm::Parameters& params);

  /// The run; a bag's scans may be held in run().scans, so read a frame's through
  /// Run::frameAt.
  const apfm::Run& run() const { return run_; }
  const QString& source() const { return source_; }
  bool isEmpty() const { return run_.frames.empty(); }
  int frameCount() const { return static_cast<int>(run_.frames.size()); }
  /// -1 when the model is empty.
  int currentIndex() const { return index_; }
  /// Null when the model is empty. Always has its scan, where the run holds it compactly
  /// (Run::scans): the model keeps the current frame expanded.
  const apfm::Frame* currentFrame() const;
  /// The current frame as the panels draw it (empty series when the model is empty).
  const FrameSeries& currentSeries() const { return series_; }
  const RunExtents& extents() const { return extents_; }
  /// Every frame's facts (the Series panel, series.csv), kept as frames are appended or replaced.
  const RunFacts& facts() const { return facts_; }

  /// Adds `run` to the comparison under `name`; it matches by index when it has the main run's
  /// scans, by time otherwise. A compared bag's frames are solved as the main run's are. Does
  /// nothing on an empty model (there is no timeline to share). Measures the run
  /// (summarizeRun) on this thread.
  void addComparison(apfm::Run run, const QString& name);
  /// The same with the run already measured off the GUI thread (RunLoader).
  void addComparison(apfm::Run run, const QString& name, RunSummary summary);
  /// The what-if's re-solved run (replaces the previous one; nothing removes it). It has the
  /// main run's scans, so it matches by index.
  void setWhatIf(std::optional<apfm::Run> run, const QString& name);
  /// Replaces frame `index` of the what-if's run (the current frame re-solved at once while the
  /// whole run is re-solved off the GUI thread).
  void replaceWhatIfFrame(int index, apfm::Frame frame);
  void removeComparison(int position);
  const std::vector<ComparedRun>& comparisons() const { return compared_; }
  /// The what-if's run among the comparisons, or null.
  const ComparedRun* whatIf() const;
  /// 1 + the number of compared runs.
  int runCount() const { return 1 + static_cast<int>(compared_.size()); }
  QString runName(int run) const;
  void setRunName(int run, const QString& name);
  QColor runColour(int run) const;

  /// The run's parameters (meta.parameters), or the defaults for files that carry none.
  const apfm::Parameters& parameters() const { return params_; }
  bool hasRunParameters() const { return params_from_run_; }
  /// The obstacle threshold the scan plot draws (metres).
  double thresholdM() const { return params_.threshold; }
  /// The range readings are cleaned against for the current frame (metres).
  double rangeMaxM() const;
  /// Frame `index` written the one way the plotter writes frame numbers: "11 / 27", counting
  /// from 0 as the files do, over the last frame's index.
  QString frameText(int index) const;
  /// How the run ended, as people read it ("collision", "reached (wall ahead)"); empty for a
  /// run in progress or a file that does not say (the paper node's).
  QString statusText() const;
  /// The status word of formats.md shown to people: `reached_wall_ahead` is "reached (wall
  /// ahead)", the others as written.
  static QString statusText(const std::string& status);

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
  /// Runs were added to or removed from the comparison, or one changed (its frames, its name);
  /// frameChanged follows.
  void comparisonChanged();

 private:
  FactsOptions factsOptions() const;
  /// The planner of params_ for frames without fields (null when the parameters are invalid).
  void makePlanner();
  /// Expands the current frame where its scan is stored and converts it into series_.
  void convertCurrent();
  void matchComparisons();
  void emitComparisonChanged();

  apfm::Run run_;
  apfm::Frame expanded_;         // the current frame with its scan, when run_ stores it compactly
  std::vector<float> readings_;  // a float scan's readings on their way into run_.scans
  QString source_;
  apfm::Parameters params_;
  bool params_from_run_ = false;
  int index_ = -1;
  FrameSeries series_;
  RunExtents extents_;
  RunFacts facts_;
  std::unique_ptr<apfm::Planner> planner_;
  QString name_;
  std::vector<ComparedRun> compared_;
};

}  // namespace apfm::plotter
