#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <QUrl>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "apfm/bag/bag_run.h"
#include "apfm/bag/foxglove_client_protocol.h"
#include "apfm/frame.h"
#include "apfm/parameters.h"
#include "apfm/planner.h"

class QWebSocket;

namespace apfm::plotter {

class RobotRecording;

/// A connection to a robot's Foxglove WebSocket server (foxglove_bridge): the socket (Qt
/// WebSockets) around bag::FoxgloveClientProtocol. Each LaserScan becomes a frame: its time
/// counts from the first scan's stamp (after a reconnect the timeline goes on where the stamps
/// say; a scan not newer than the last one is skipped), its pose is the odometry's at its stamp
/// (bag::poseAt: a scan waits for the odometry after it, at most until the next scan, so that
/// its pose is the bag's), and it is solved with the parameters
/// (setParameters) here, on the connection's thread. Frames are handed to the window through
/// takeFrames(), a queue guarded by a mutex, as soon as they are solved (the window takes what
/// came whenever it draws, never waits on the network, nor on the odometry: the pose follows as
/// a fix), and recorded (setRecording) once their pose is known.
///
/// The first connection must succeed: no server there, a server that is no (Foxglove) WebSocket
/// server, one that refuses both subprotocols, or no LaserScan channel within 5 s is failed(),
/// one line naming the URL. Once connected, a dropped connection is retried with backoff (0.25 s
/// doubling, at most 2 s between attempts) until stop().
///
/// Lives on one thread: construct it there or moveToThread() before start(); its slots are
/// called through queued invocations from other threads; takeFrames() and counts() from any.
class RobotConnection : public QObject {
  Q_OBJECT

 public:
  enum class State { kIdle, kConnecting, kConnected, kReconnecting, kFailed, kStopped };
  Q_ENUM(State)

  /// The counts the status bar and the summary show.
  struct Counts {
    std::uint64_t frames = 0;      ///< frames made from the scans received
    std::uint64_t refused = 0;     ///< messages that did not decode or solve
    std::uint64_t reconnects = 0;  ///< connections made again after one dropped
    std::uint64_t messages = 0;    ///< binary messages received
    /// Scans received and decoded that made no frame of the output: older than the newest
    /// scan (out of order; one sent again, of a stamp the timeline has, is no drop), or not
    /// kept by the recording (its write failed). The window adds the frames it did not draw.
    std::uint64_t dropped = 0;
  };

  RobotConnection(QUrl url, apfm::bag::TopicChoice topics, apfm::Parameters params,
                  QObject* parent = nullptr);
  ~RobotConnection() override;

  /// Seconds the first connection may go without a LaserScan channel before failing.
  static constexpr int kScanWaitMs = 5000;
  /// The longest wait between two attempts to reconnect.
  static constexpr int kMaxBackoffMs = 2000;

  /// `text` as a server's URL: ws:// or wss://, `HOST:PORT` taken as ws://, the bridge's port
  /// 8765 when none is given. Throws apfm::Error "<text>: ..." for anything else.
  static QUrl parseUrl(const QString& text);

  const QUrl& url() const { return url_; }
  Counts counts() const;
  /// A frame's pose once the odometry after its scan came (interpolated at its stamp, as a bag's
  /// is), where it differs from the pose it was handed over with (the odometry's before it).
  struct PoseFix {
    std::uint64_t frame = 0;  ///< the frame's number: 0 the connection's first
    std::optional<apfm::Pose2D> pose;
  };
  /// The frames made since the last call (moved out), oldest first, each handed over as soon as
  /// its scan is solved (its pose the last odometry's so far); `arrived_ns`, when given, gets
  /// each one's arrival (its scan's message received: steady_clock, ns), `poses` the poses fixed
  /// since the last call, of frames handed over already or in this call.
  std::vector<apfm::Frame> takeFrames(std::vector<std::int64_t>* arrived_ns = nullptr,
                                      std::vector<PoseFix>* poses = nullptr);
  /// Whether takeFrames() is fed (the window's view). Off in the headless recorder.
  void setFeedsWindow(bool feeds) { feeds_window_ = feeds; }

 public slots:
  void start();
  /// Closes the socket and stops reconnecting; the recording, if any, is written (recordingDone).
  void stop();
  /// The parameters the next frames are solved with (bad ones are refused with warning()).
  void setParameters(const apfm::Parameters& params);
  /// Starts recording to `path` (.json or .mcap) from the next frame; "" stops and writes the
  /// recording so far (recordingDone).
  void setRecording(const QString& path);

 signals:
  void stateChanged(apfm::plotter::RobotConnection::State state, const QString& text);
  /// New frames wait in takeFrames() (emitted when the queue was empty).
  void framesReady();
  /// The first connection did not succeed: one line naming the URL and what was wrong.
  void failed(const QString& line);
  /// A recording was written (`error` empty) or could not be (`error` says why; the journal stays).
  void recordingDone(const QString& path, std::uint64_t frames, const QString& error);
  void warning(const QString& line);

 private:
  void open();
  void onConnected();
  void onDisconnected();
  void onText(const QString& text);
  void onBinary(const QByteArray& data);
  void send(const std::vector<std::string>& texts);
  void fail(const QString& line);
  void setState(State state, const QString& text);
  void scheduleReconnect();
  struct HeldScan {
    std::int64_t stamp_ns = 0;
    std::uint64_t frame_number = 0;
    apfm::Frame frame;  ///< solved, its pose the odometry's before it
  };
  void addScan(const apfm::bag::FoxgloveMessage& message, std::int64_t arrived_ns);
  void countDropped();
  /// Gives the scans held for their pose theirs (`all`: every one, e.g. at stop).
  void release(bool all);
  /// The frame's pose interpolated, recorded, and the window told when its pose changed.
  void finishFrame(HeldScan& held);
  void finishRecording();
  QString socketProblem() const;

  QUrl url_;
  QString source_;
  apfm::bag::FoxgloveClientProtocol protocol_;
  apfm::Parameters params_;
  std::unique_ptr<apfm::Planner> planner_;
  QWebSocket* socket_ = nullptr;
  QTimer reconnect_timer_;
  QTimer scan_wait_timer_;
  int backoff_ms_ = 250;
  State state_ = State::kIdle;
  bool ever_connected_ = false;  ///< a LaserScan channel was subscribed once: drops are retried
  bool stopping_ = false;
  std::vector<apfm::bag::TimedPose> poses_;  ///< odometry of the last seconds, by time
  std::optional<std::int64_t> start_ns_, last_ns_;
  std::vector<HeldScan> held_;               ///< scans waiting for the odometry after them
  std::vector<std::int64_t> recent_stamps_;  ///< of the last frames made, a ring (duplicates)
  std::size_t recent_next_ = 0;
  std::unique_ptr<RobotRecording> recording_;
  std::atomic<bool> feeds_window_{true};

  mutable std::mutex mutex_;  ///< guards pending_ and counts_
  std::vector<apfm::Frame> pending_;
  std::vector<std::int64_t> pending_arrived_ns_;
  std::vector<PoseFix> pending_poses_;
  Counts counts_;
};

}  // namespace apfm::plotter
