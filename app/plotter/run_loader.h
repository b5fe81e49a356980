#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <atomic>
#include <memory>
#include <string>

#include "apfm/run.h"
#include "run_summary.h"

class QProgressDialog;
class QWidget;

namespace apfm::plotter {

class RunModel;

/// Reads runs (forces files, recordings, ROS 2 bags: whatever apfm::bag::loadRun reads) off the GUI
/// thread (QtConcurrent) into a RunModel, with a progress dialog and Cancel. The model only changes
/// when a read succeeds, so a bad or cancelled file leaves what was open before. A file can also go
/// into the comparison with the open run (RunModel::addComparison) instead of replacing it.
class RunLoader : public QObject {
  Q_OBJECT

 public:
  /// `dialog_parent` hosts the progress dialog; null means no dialog (tests, headless use).
  RunLoader(RunModel* model, QWidget* dialog_parent, QObject* parent = nullptr);
  ~RunLoader() override;

  enum class Mode { Open, Compare };

  /// Starts reading `path`. Returns false (and does nothing) while another read is running.
  bool load(const QString& path, Mode mode = Mode::Open);
  /// Adds `paths` to the comparison one after the other once the running read has finished
  /// (`apfm-plotter A B C`); a file that fails is reported and the next one still read.
  void queueComparisons(const QStringList& paths);
  bool isBusy() const { return busy_; }
  /// Asks the running read to stop; `cancelled` follows.
  void cancel();

 signals:
  /// The file is in the model.
  void loaded(const QString& path);
  /// The file is in the model's comparison.
  void compared(const QString& path);
  /// The read failed; `message` is the reader's one line ("<file>: <place>: <what>").
  void failed(const QString& path, const QString& message);
  void cancelled(const QString& path);

 private:
  struct Result {
    std::shared_ptr<apfm::Run> run;
    std::shared_ptr<RunSummary> summary;  ///< measured beside the reading
    std::string error;
  };

  void finish();
  void loadNextQueued();
  void showProgress();

  RunModel* model_;
  QPointer<QWidget> dialog_parent_;
  QPointer<QProgressDialog> dialog_;
  QFutureWatcher<Result> watcher_;
  QTimer progress_timer_;
  QString path_;
  Mode mode_ = Mode::Open;
  QStringList queue_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::shared_ptr<std::atomic<int>> permille_;
  bool busy_ = false;
};

}  // namespace apfm::plotter
