#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>
#include <atomic>
#include <memory>
#include <string>

#include "apfm/run.h"

class QProgressDialog;
class QWidget;
class RunModel;

/// Reads runs (forces files, recordings, ROS 2 bags: whatever apfm::bag::loadRun reads) off the GUI
/// thread (QtConcurrent) into a RunModel, with a progress dialog and Cancel. The model only changes
/// when a read succeeds, so a bad or cancelled file leaves what was open before.
class RunLoader : public QObject {
  Q_OBJECT

 public:
  /// `dialog_parent` hosts the progress dialog; null means no dialog (tests, headless use).
  RunLoader(RunModel* model, QWidget* dialog_parent, QObject* parent = nullptr);
  ~RunLoader() override;

  /// Starts reading `path`. Returns false (and does nothing) while another read is running.
  bool load(const QString& path);
  bool isBusy() const { return busy_; }
  /// Asks the running read to stop; `cancelled` follows.
  void cancel();

 signals:
  /// The file is in the model.
  void loaded(const QString& path);
  /// The read failed; `message` is the reader's one line ("<file>: <place>: <what>").
  void failed(const QString& path, const QString& message);
  void cancelled(const QString& path);

 private:
  struct Result {
    std::shared_ptr<apfm::Run> run;
    std::string error;
  };

  void finish();
  void showProgress();

  RunModel* model_;
  QPointer<QWidget> dialog_parent_;
  QPointer<QProgressDialog> dialog_;
  QFutureWatcher<Result> watcher_;
  QTimer progress_timer_;
  QString path_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::shared_ptr<std::atomic<int>> permille_;
  bool busy_ = false;
};
