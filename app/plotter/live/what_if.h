#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QTimer>
#include <memory>
#include <optional>
#include <set>

#include "apfm/parameters.h"
#include "apfm/run.h"

namespace apfm::plotter {

class ChangedFramesStrip;
class RunModel;

/// What-if on a recorded run with scans: re-solves it with other parameters (apfm::resolveRun,
/// off the GUI thread) and publishes the result through the model as a compared run
/// (RunModel::setWhatIf), so every panel shows its fields, safe direction and values beside the
/// recording's; the frames whose safe direction changes are marked on a strip under the
/// timeline. The recorded frames in the model stay as recorded.
class WhatIf : public QObject {
  Q_OBJECT

 public:
  WhatIf(RunModel* model, ChangedFramesStrip* strip, QObject* parent = nullptr);
  ~WhatIf() override;

  /// Takes the model's run as the recorded one (nothing to compare when it has no scan). The run
  /// is copied at the first apply(), not here: a copy at every load would double the plotter's
  /// memory for every file opened (a one-hour bag's scans are 100 MB) for a what-if that most
  /// openings never ask for. Until then the model's run is the recorded one: a new load takes
  /// again, a live session clears.
  void takeRecorded();
  /// Drops the comparison (e.g. a live session took the model).
  void clear();
  bool hasRecorded() const { return has_recorded_; }
  /// Re-solves with `params`: the current frame at once, the whole run shortly after (a burst of
  /// edits while dragging a slider starts one re-solve). Throws apfm::Error on bad parameters.
  void apply(const apfm::Parameters& params);
  /// The last whole-run re-solve, if one finished for the current parameters: the model's
  /// what-if run (held once: for a one-hour bag a re-solved run is most of a GB); null before.
  const apfm::Run* resolved() const;

 signals:
  /// A whole-run re-solve finished (or failed: `error` is its one line).
  void resolvedRun(const QString& error);

 private:
  struct Result {
    /// Shared, so that handing the result over copies a pointer, not the run (for a one-hour
    /// bag most of a GB).
    std::shared_ptr<apfm::Run> run;
    std::string error;
  };

  void showCurrent();
  void startResolve();
  void finishResolve();
  /// The compared run's name: what differs from the recording ("what-if: sech").
  QString runName() const;
  /// The frames whose safe direction the re-solved run changes (ChangedFramesStrip's).
  std::vector<std::size_t> changedFrames(const apfm::Run& resolved) const;

  RunModel* model_;
  ChangedFramesStrip* strip_;
  bool has_recorded_ = false;
  std::shared_ptr<const apfm::Run> recorded_;  ///< the copy, from the first apply() on
  std::optional<apfm::Parameters> params_;
  bool resolved_ = false;  ///< the model's what-if run is the whole re-solved run
  QTimer debounce_;
  QFutureWatcher<Result> watcher_;
  bool again_ = false;
  /// Frames of the preview already re-solved for the current parameters.
  std::set<std::size_t> solved_;
};

}  // namespace apfm::plotter
