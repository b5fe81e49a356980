#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <cstdint>
#include <optional>
#include <vector>

#include "live/robot_connection.h"

class QAction;
class QLabel;
class QMainWindow;
class QMenu;
class QThread;
class QToolBar;

namespace apfm::plotter {

class LiveController;
class RunLoader;
class RunModel;

/// Puts a running robot into the window (File → Connect to Robot…, `apfm-plotter --connect
/// URL`): a RobotConnection on a thread of its own (the socket, decoding, solving and recording
/// never run on the GUI thread), its frames appended to the model as they come (scan, time and
/// pose: the model solves the frame shown with the Parameters dock's values, as for a bag), the
/// timeline growing. With Follow on the newest frame is shown; frames that came while the
/// window was still drawing an older one are not drawn (counted as dropped); scrubbing back
/// turns Follow off, the Follow action turns it on again. The status bar shows the connection's
/// state, the frames per second and the dropped frames. Record writes every frame received
/// (RobotConnection::setRecording) until it is turned off or the connection stops.
class RobotController : public QObject {
  Q_OBJECT

 public:
  RobotController(QMainWindow* window, RunModel* model, RunLoader* loader, LiveController* live);
  ~RobotController() override;

  /// Adds Connect to Robot…, Record Robot… and Disconnect to `file`.
  void addFileActions(QMenu* file);
  QToolBar* toolBar() const { return bar_; }

  /// Connects to `url` (the model is given to the robot's run); `record`, when not empty, starts
  /// recording to it at once. Errors show in the status bar and a message box.
  void connectTo(const QString& url, const QString& scan_topic = {}, const QString& odom_topic = {},
                 const QString& record = {});
  /// Stops the connection (a recording is written). The frames stay in the model.
  void disconnectFromRobot();
  /// Starts recording to `path`, or stops and writes the recording with "".
  void setRecording(const QString& path);
  bool isConnected() const { return connection_ != nullptr; }
  bool follows() const;
  void setFollow(bool follow);
  /// The span the Series panel shows while following (seconds; 0 the whole session): the
  /// Connect dialog's, kept in QSettings. seriesSpanChanged says what it shows now.
  double seriesSpanS() const { return series_span_s_; }
  void setSeriesSpanS(double seconds);
  /// Frames received that were not drawn: they came while the window still drew an older one
  /// (they are in the timeline), or made no frame at all (RobotConnection::Counts::dropped).
  std::uint64_t droppedFrames() const;
  /// When the newest frame taken arrived (its scan's message received; steady_clock ns, 0
  /// before the first): the latency benchmark's start.
  std::int64_t newestArrivalNs() const { return newest_arrived_ns_; }
  /// What the status bar shows about the connection ("" without one).
  QString statusText() const;
  /// Stops before the window closes.
  void shutdown();

 signals:
  /// A recording was written (`error` empty) or was not.
  void recordingDone(const QString& path, std::uint64_t frames, const QString& error);
  /// The span the Series panel is to show now: seriesSpanS() while connected and following,
  /// else 0 (the whole session).
  void seriesSpanChanged(double seconds);

 private:
  void chooseAndConnect();
  void chooseRecording();
  void takeFrames();
  void updateStatus();
  void applyParameters();
  void updateSeriesSpan();

  QMainWindow* window_;
  RunModel* model_;
  LiveController* live_;
  QToolBar* bar_;
  QAction* connect_action_ = nullptr;
  QAction* record_action_ = nullptr;
  QAction* disconnect_action_ = nullptr;
  QAction* follow_action_;
  QLabel* status_;
  QThread* thread_ = nullptr;
  RobotConnection* connection_ = nullptr;  ///< lives on thread_, deleted as it ends
  QString state_text_;
  QString recording_path_;
  QTimer status_timer_;
  QElapsedTimer rate_clock_;
  std::uint64_t rate_frames_ = 0;
  double rate_hz_ = 0.0;
  std::uint64_t dropped_ = 0;
  std::uint64_t connection_dropped_ = 0;  ///< the last connection's, kept after it ends
  std::vector<std::int64_t> arrived_ns_;
  std::vector<RobotConnection::PoseFix> pose_fixes_;
  std::int64_t newest_arrived_ns_ = 0;
  double series_span_s_;
  double shown_span_s_ = 0.0;
  bool moving_ = false;  ///< the controller moves the current frame (not the user)
};

}  // namespace apfm::plotter
