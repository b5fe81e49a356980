#include "run_loader.h"

#include <QFileInfo>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrentRun>
#include <exception>
#include <utility>

#include "apfm/bag/run_reader.h"
#include "apfm/error.h"
#include "background_pool.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {
// Reading is most of the progress bar; measuring the run (solving a bag's every scan) the rest.
constexpr double kReadingShare = 0.8;
}  // namespace

RunLoader::RunLoader(RunModel* model, QWidget* dialog_parent, QObject* parent)
    : QObject(parent), model_(model), dialog_parent_(dialog_parent) {
  connect(&watcher_, &QFutureWatcher<Result>::finished, this, &RunLoader::finish);
  progress_timer_.setInterval(50);
  connect(&progress_timer_, &QTimer::timeout, this, &RunLoader::showProgress);
}

RunLoader::~RunLoader() {
  if (busy_) {
    cancel_->store(true);
    watcher_.waitForFinished();
  }
}

void RunLoader::queueComparisons(const QStringList& paths) {
  queue_.append(paths);
  if (!busy_) loadNextQueued();
}

void RunLoader::loadNextQueued() {
  if (queue_.isEmpty() || busy_) return;
  load(queue_.takeFirst(), Mode::Compare);
}

bool RunLoader::load(const QString& path, Mode mode) {
  if (busy_) return false;
  busy_ = true;
  path_ = path;
  mode_ = mode;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  permille_ = std::make_shared<std::atomic<int>>(0);
  auto cancel = cancel_;
  auto permille = permille_;
  const std::string file = path.toStdString();
  apfm::bag::LoadOptions options;
  // The open run's scans stay float32 (the model expands a frame's when it is shown); compared
  // runs keep doubles, as the panels read their matched frames directly.
  options.compact_scans = mode == Mode::Open;
  watcher_.setFuture(QtConcurrent::run(backgroundPool(), [file, options, cancel, permille]() {
    Result result;
    try {
      result.run = std::make_shared<apfm::Run>(apfm::bag::loadRun(
          file, options,
          [permille](double fraction) {
            permille->store(static_cast<int>(fraction * kReadingShare * 1000));
          },
          cancel.get()));
      // The window's first frame waits for this: measured here, not on the GUI thread
      // (opened and compared runs alike: a compared bag's frames are solved for its series).
      if (!cancel->load()) {
        result.summary = std::make_shared<RunSummary>(summarizeRun(
            *result.run,
            [permille](double fraction) {
              permille->store(
                  static_cast<int>((kReadingShare + fraction * (1 - kReadingShare)) * 1000));
            },
            cancel.get()));
      }
    } catch (const std::exception& error) {
      // apfm::Error already names the file; anything else (bad_alloc...) gets it added.
      result.error =
          dynamic_cast<const apfm::Error*>(&error) ? error.what() : file + ": " + error.what();
    }
    return result;
  }));

  if (dialog_parent_) {
    dialog_ = new QProgressDialog(tr("Loading %1…").arg(QFileInfo(path).fileName()), tr("Cancel"),
                                  0, 1000, dialog_parent_);
    dialog_->setWindowTitle(tr("Opening file"));
    dialog_->setWindowModality(Qt::WindowModal);
    dialog_->setMinimumDuration(400);
    dialog_->setAutoClose(false);
    dialog_->setAutoReset(false);
    dialog_->setValue(0);
    connect(dialog_, &QProgressDialog::canceled, this, &RunLoader::cancel);
  }
  progress_timer_.start();
  return true;
}

void RunLoader::cancel() {
  if (busy_) cancel_->store(true);
}

void RunLoader::showProgress() {
  if (dialog_ && permille_) dialog_->setValue(permille_->load());
}

void RunLoader::finish() {
  progress_timer_.stop();
  if (dialog_) {
    dialog_->hide();
    dialog_->deleteLater();
  }
  Result result = watcher_.result();
  const bool was_cancelled = cancel_->load();
  busy_ = false;
  const QString path = path_;
  if (result.run && result.summary && !was_cancelled && mode_ == Mode::Compare) {
    model_->addComparison(std::move(*result.run), QFileInfo(path).fileName(),
                          std::move(*result.summary));
    emit compared(path);
  } else if (result.run && result.summary && !was_cancelled) {
    model_->setRun(std::move(*result.run), path, std::move(*result.summary));
    emit loaded(path);
  } else if (was_cancelled) {
    queue_.clear();
    emit cancelled(path);
  } else {
    emit failed(path, QString::fromStdString(result.error));
  }
  loadNextQueued();
}

}  // namespace apfm::plotter
