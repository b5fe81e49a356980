#include "live/robot_controller.h"

#include <QAction>
#include <QCoreApplication>
#include <QFileDialog>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QThread>
#include <QToolBar>
#include <algorithm>

#include "apfm/error.h"
#include "error_line.h"
#include "live/live_controller.h"
#include "live/live_session.h"
#include "live/robot_connect_dialog.h"
#include "live/robot_connection.h"
#include "live/what_if.h"
#include "panels/parameters_panel.h"
#include "run_loader.h"
#include "run_model.h"

namespace apfm::plotter {

RobotController::RobotController(QMainWindow* window, RunModel* model, RunLoader* loader,
                                 LiveController* live)
    : QObject(window),
      window_(window),
      model_(model),
      live_(live),
      bar_(new QToolBar(tr("Robot"), window)),
      follow_action_(new QAction(tr("&Follow"), this)),
      status_(new QLabel(window)),
      series_span_s_(RobotConnectDialog::savedSeriesSpanS()) {
  bar_->setObjectName(QStringLiteral("robotBar"));
  follow_action_->setCheckable(true);
  follow_action_->setChecked(true);
  follow_action_->setToolTip(tr("Show the newest frame as it comes"));
  connect(follow_action_, &QAction::toggled, this, [this](bool on) {
    if (on && model_->frameCount() > 0) {
      moving_ = true;
      model_->setCurrentIndex(model_->frameCount() - 1);
      moving_ = false;
    }
    updateSeriesSpan();
  });
  bar_->addAction(follow_action_);
  bar_->hide();
  window->statusBar()->addPermanentWidget(status_);
  status_->hide();
  // Scrubbing back while live stops following; Follow returns to the newest frame.
  connect(model_, &RunModel::frameChanged, this, [this](int index) {
    if (!moving_ && connection_ && index < model_->frameCount() - 1) setFollow(false);
  });
  connect(loader, &RunLoader::loaded, this, &RobotController::disconnectFromRobot);
  connect(live_->parametersPanel(), &ParametersPanel::parametersChanged, this,
          &RobotController::applyParameters);
  status_timer_.setInterval(1000);
  connect(&status_timer_, &QTimer::timeout, this, &RobotController::updateStatus);
}

RobotController::~RobotController() {
  // The window's model and widgets may be gone already: only the thread is stopped here (the
  // window's close calls shutdown(), which also takes the last frames and says what was written).
  if (!thread_) return;
  QMetaObject::invokeMethod(connection_, &RobotConnection::stop, Qt::QueuedConnection);
  thread_->quit();
  thread_->wait();
}

void RobotController::addFileActions(QMenu* file) {
  connect_action_ =
      file->addAction(tr("Connect to &Robot…"), this, &RobotController::chooseAndConnect);
  record_action_ = file->addAction(tr("Re&cord Robot…"), this, &RobotController::chooseRecording);
  record_action_->setCheckable(true);
  record_action_->setEnabled(false);
  disconnect_action_ =
      file->addAction(tr("&Disconnect from Robot"), this, &RobotController::disconnectFromRobot);
  disconnect_action_->setEnabled(false);
  bar_->addAction(record_action_);
}

std::uint64_t RobotController::droppedFrames() const {
  return dropped_ + (connection_ ? connection_->counts().dropped : connection_dropped_);
}

bool RobotController::follows() const { return follow_action_->isChecked(); }
void RobotController::setFollow(bool follow) { follow_action_->setChecked(follow); }

void RobotController::setSeriesSpanS(double seconds) {
  series_span_s_ = std::max(0.0, seconds);
  updateSeriesSpan();
}

void RobotController::updateSeriesSpan() {
  const double span = connection_ && follows() ? series_span_s_ : 0.0;
  if (span == shown_span_s_) return;
  shown_span_s_ = span;
  emit seriesSpanChanged(span);
}

void RobotController::chooseAndConnect() {
  RobotConnectDialog dialog(window_);
  if (dialog.exec() != QDialog::Accepted) return;
  series_span_s_ = dialog.seriesSpanS();
  connectTo(dialog.url(), dialog.scanTopic(), dialog.odomTopic());
}

void RobotController::chooseRecording() {
  if (!recording_path_.isEmpty()) {
    setRecording(QString());
    return;
  }
  const QString path =
      QFileDialog::getSaveFileName(window_, tr("Record Robot"), QString(),
                                   tr("MCAP recording (*.mcap);;JSON recording (*.json)"));
  if (path.isEmpty()) {
    record_action_->setChecked(false);
    return;
  }
  setRecording(path);
}

void RobotController::connectTo(const QString& url_text, const QString& scan_topic,
                                const QString& odom_topic, const QString& record) {
  QUrl url;
  try {
    url = RobotConnection::parseUrl(url_text);
  } catch (const apfm::Error& e) {
    QMessageBox::warning(window_, tr("Connect to Robot"), errorLine(QString::fromUtf8(e.what())));
    return;
  }
  disconnectFromRobot();
  RobotConnectDialog::addRecentUrl(url.toString());
  // The robot's run replaces what the window showed (a live simulation stops, a what-if goes).
  live_->session()->stop();
  live_->whatIf()->clear();
  apfm::Run run;
  run.meta = apfm::RecordingMeta{};
  run.meta->parameters = live_->parametersPanel()->parameters();
  model_->setRun(std::move(run), url.toString());
  model_->setParameters(live_->parametersPanel()->parameters());
  dropped_ = 0;
  connection_dropped_ = 0;
  newest_arrived_ns_ = 0;
  rate_frames_ = 0;
  rate_hz_ = 0.0;
  rate_clock_.start();

  thread_ = new QThread(this);
  thread_->setObjectName(QStringLiteral("robot connection"));
  auto* connection = new RobotConnection(
      url, apfm::bag::TopicChoice{scan_topic.toStdString(), odom_topic.toStdString()},
      live_->parametersPanel()->parameters());
  connection->moveToThread(thread_);
  connect(thread_, &QThread::finished, connection, &QObject::deleteLater);
  connection_ = connection;
  connect(connection, &RobotConnection::framesReady, this, &RobotController::takeFrames);
  connect(connection, &RobotConnection::stateChanged, this,
          [this](RobotConnection::State, const QString& text) {
            state_text_ = text;
            updateStatus();
          });
  connect(connection, &RobotConnection::failed, this, [this](const QString& line) {
    window_->statusBar()->showMessage(errorLine(line), 0);
    QMessageBox::warning(window_, tr("Connect to Robot"), errorLine(line));
    disconnectFromRobot();
  });
  connect(connection, &RobotConnection::warning, this, [this](const QString& line) {
    window_->statusBar()->showMessage(errorLine(line), 8000);
  });
  connect(connection, &RobotConnection::recordingDone, this,
          [this](const QString& path, std::uint64_t frames, const QString& error) {
            if (error.isEmpty()) {
              window_->statusBar()->showMessage(
                  tr("Recorded %1 frames to %2").arg(frames).arg(path), 8000);
            } else {
              QMessageBox::warning(window_, tr("Record Robot"), errorLine(error));
            }
            emit recordingDone(path, frames, error);
          });
  thread_->start();
  QMetaObject::invokeMethod(connection, &RobotConnection::start, Qt::QueuedConnection);
  if (!record.isEmpty()) setRecording(record);
  if (connect_action_) {
    disconnect_action_->setEnabled(true);
    record_action_->setEnabled(true);
  }
  bar_->show();
  status_->show();
  status_timer_.start();
  setFollow(true);
  updateSeriesSpan();
}

void RobotController::setRecording(const QString& path) {
  if (!connection_) return;
  recording_path_ = path;
  QMetaObject::invokeMethod(
      connection_, [c = connection_, path] { c->setRecording(path); }, Qt::QueuedConnection);
  if (record_action_) record_action_->setChecked(!path.isEmpty());
  updateStatus();
}

void RobotController::disconnectFromRobot() {
  if (!thread_) return;
  takeFrames();
  if (connection_) {
    // Stop runs on the connection's thread (it writes the recording there), then the thread
    // ends; the wait is for the last counts (the connection never waits on this thread).
    std::uint64_t dropped = 0;
    QMetaObject::invokeMethod(
        connection_,
        [c = connection_, &dropped] {
          c->stop();
          dropped = c->counts().dropped;
        },
        Qt::BlockingQueuedConnection);
    connection_dropped_ = dropped;
    // What the stop made: the last frames' poses once every held scan was given its own.
    takeFrames();
  }
  thread_->quit();
  thread_->wait();
  // The thread's end deleted the connection (deleteLater on finished): the queued signals
  // delivered below (the recording's result, its last state) must not read it.
  connection_ = nullptr;
  // The recording's result came as a queued signal: deliver it before the thread goes.
  QCoreApplication::sendPostedEvents(this);
  delete thread_;
  thread_ = nullptr;
  recording_path_.clear();
  status_timer_.stop();
  if (connect_action_) {
    disconnect_action_->setEnabled(false);
    record_action_->setEnabled(false);
    record_action_->setChecked(false);
  }
  state_text_ = tr("disconnected");
  updateStatus();
  updateSeriesSpan();
}

void RobotController::shutdown() { disconnectFromRobot(); }

void RobotController::takeFrames() {
  if (!connection_) return;
  std::vector<apfm::Frame> frames = connection_->takeFrames(&arrived_ns_, &pose_fixes_);
  if (!frames.empty()) newest_arrived_ns_ = arrived_ns_.back();
  // Frame numbers count the connection's frames, which are the model's from its first.
  const auto applyPoses = [this] {
    for (const RobotConnection::PoseFix& fix : pose_fixes_) {
      if (fix.frame < static_cast<std::uint64_t>(model_->frameCount())) {
        model_->setFramePose(static_cast<int>(fix.frame), fix.pose);
      }
    }
  };
  // Before the new frames are appended (the panels draw the path then), and after for theirs.
  applyPoses();
  if (frames.empty()) return;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    apfm::Frame& frame = frames[i];
    // The panels take a batch once (framesAppended for its last frame): each one's redrawing
    // costs a pass over the session, which at 40 Hz, or when the window was busy, would make
    // it fall further behind. The model's first frame is said at once (it becomes current).
    const bool last = i + 1 == frames.size();
    const QSignalBlocker quiet(last || model_->frameCount() == 0 ? nullptr : model_);
    // The model solves the frame shown with the dock's values; fields of every frame would take
    // ten times the scans' memory over a long session.
    // (Emptied with their room: clear() would keep each frame's 17 kB of fields allocated.)
    frame.repulsive = {};
    frame.attractive = {};
    frame.total = {};
    frame.safe_angle_deg.reset();
    frame.obstacles.reset();
    // A LaserScan's ranges are float32: kept as a bag's are, in the model's compact store.
    model_->appendFrame(std::move(frame), true);
  }
  applyPoses();
  rate_frames_ += frames.size();
  if (follows()) {
    // Only the newest is drawn: the others came while the window was busy with an older one.
    dropped_ += frames.size() - 1;
    moving_ = true;
    model_->setCurrentIndex(model_->frameCount() - 1);
    moving_ = false;
  }
}

void RobotController::applyParameters() {
  if (!connection_) return;
  const apfm::Parameters params = live_->parametersPanel()->parameters();
  try {
    params.validate();
  } catch (const apfm::Error&) {
    return;  // the live controller says what is wrong
  }
  model_->setParameters(params);
  QMetaObject::invokeMethod(
      connection_, [c = connection_, params] { c->setParameters(params); }, Qt::QueuedConnection);
}

QString RobotController::statusText() const {
  if (state_text_.isEmpty()) return {};
  QString text = state_text_;
  if (connection_) {
    const RobotConnection::Counts counts = connection_->counts();
    text += tr(" · %1 frames/s · dropped %2").arg(rate_hz_, 0, 'f', 1).arg(droppedFrames());
    if (counts.refused > 0) text += tr(" · refused %1").arg(counts.refused);
    if (counts.reconnects > 0) text += tr(" · reconnects %1").arg(counts.reconnects);
    if (!recording_path_.isEmpty()) text += tr(" · recording");
  }
  return text;
}

void RobotController::updateStatus() {
  if (rate_clock_.isValid() && rate_clock_.elapsed() >= 1000) {
    rate_hz_ =
        static_cast<double>(rate_frames_) * 1000.0 / static_cast<double>(rate_clock_.restart());
    rate_frames_ = 0;
  }
  status_->setText(statusText());
}

}  // namespace apfm::plotter
