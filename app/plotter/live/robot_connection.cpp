#include "live/robot_connection.h"

#include <QStringList>
#include <QWebSocket>
#include <QWebSocketHandshakeOptions>
#include <algorithm>
#include <chrono>
#include <climits>

#include "apfm/bag/ros_messages.h"
#include "apfm/error.h"
#include "apfm/run_resolver.h"
#include "live/robot_recording.h"

namespace apfm::plotter {
namespace {

// Odometry older than this before the newest scan is not needed for a pose (scans come at 5 to
// 40 Hz; the pose is the odometry's around the scan's stamp).
constexpr std::int64_t kKeptOdometryNs = 2'000'000'000;
// A scan of 2048 beams is 8 KiB of CDR: anything beyond this is no LiDAR a planner takes.
constexpr quint64 kMaxMessageBytes = 64ull << 20;

}  // namespace

QUrl RobotConnection::parseUrl(const QString& text) {
  const QString trimmed = text.trimmed();
  QUrl url(trimmed.contains(QStringLiteral("://")) ? trimmed : QStringLiteral("ws://") + trimmed,
           QUrl::StrictMode);
  const std::string quoted = "'" + text.toStdString() + "'";
  if (!url.isValid() || url.host().isEmpty()) {
    throw apfm::Error(quoted + ": not a server address (ws://HOST:PORT)");
  }
  if (url.scheme() != QLatin1String("ws") && url.scheme() != QLatin1String("wss")) {
    throw apfm::Error(quoted + ": a Foxglove WebSocket server's address starts with ws:// or " +
                      "wss://, not " + url.scheme().toStdString() + "://");
  }
  if (url.port() < 0) url.setPort(8765);
  return url;
}

RobotConnection::RobotConnection(QUrl url, apfm::bag::TopicChoice topics, apfm::Parameters params,
                                 QObject* parent)
    : QObject(parent),
      url_(std::move(url)),
      source_(url_.toString()),
      protocol_(std::move(topics), source_.toStdString()),
      reconnect_timer_(this),
      scan_wait_timer_(this) {
  reconnect_timer_.setSingleShot(true);
  scan_wait_timer_.setSingleShot(true);
  connect(&reconnect_timer_, &QTimer::timeout, this, &RobotConnection::open);
  connect(&scan_wait_timer_, &QTimer::timeout, this, [this] {
    if (protocol_.scanChannel()) return;
    const std::string why = protocol_.hasServerInfo() ? protocol_.noScanReason()
                                                      : source_.toStdString() + ": no serverInfo";
    fail(QString::fromStdString(why) + QStringLiteral(" within %1 s").arg(kScanWaitMs / 1000));
  });
  setParameters(params);
}

RobotConnection::~RobotConnection() {
  stopping_ = true;
  if (socket_) {
    socket_->disconnect(this);
    socket_->abort();
  }
  // A recording not stopped goes with its journal left: the connection did not end cleanly.
}

RobotConnection::Counts RobotConnection::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

std::vector<apfm::Frame> RobotConnection::takeFrames(std::vector<std::int64_t>* arrived_ns,
                                                     std::vector<PoseFix>* poses) {
  std::lock_guard lock(mutex_);
  std::vector<apfm::Frame> out;
  out.swap(pending_);
  if (arrived_ns) {
    arrived_ns->clear();
    arrived_ns->swap(pending_arrived_ns_);
  }
  pending_arrived_ns_.clear();
  if (poses) {
    poses->clear();
    poses->swap(pending_poses_);
  }
  pending_poses_.clear();
  return out;
}

void RobotConnection::countDropped() {
  std::lock_guard lock(mutex_);
  ++counts_.dropped;
}

void RobotConnection::start() {
  stopping_ = false;
  scan_wait_timer_.start(kScanWaitMs);
  open();
}

void RobotConnection::open() {
  if (stopping_) return;
  if (socket_) {
    socket_->disconnect(this);
    socket_->deleteLater();
  }
  socket_ = new QWebSocket(QString(), QWebSocketProtocol::VersionLatest, this);
  socket_->setMaxAllowedIncomingMessageSize(kMaxMessageBytes);
  connect(socket_, &QWebSocket::connected, this, &RobotConnection::onConnected);
  connect(socket_, &QWebSocket::disconnected, this, &RobotConnection::onDisconnected);
  // A refused connection or a failed handshake may end without `disconnected`.
  connect(socket_, qOverload<QAbstractSocket::SocketError>(&QWebSocket::error), this,
          [this](QAbstractSocket::SocketError) { onDisconnected(); });
  connect(socket_, &QWebSocket::textMessageReceived, this, &RobotConnection::onText);
  connect(socket_, &QWebSocket::binaryMessageReceived, this, &RobotConnection::onBinary);
  protocol_.reset();
  QWebSocketHandshakeOptions options;
  QStringList names;
  for (const std::string& name : apfm::bag::FoxgloveClientProtocol::subprotocols()) {
    names << QString::fromStdString(name);
  }
  options.setSubprotocols(names);
  setState(
      ever_connected_ ? State::kReconnecting : State::kConnecting,
      (ever_connected_ ? QStringLiteral("reconnecting to ") : QStringLiteral("connecting to ")) +
          source_);
  socket_->open(url_, options);
}

QString RobotConnection::socketProblem() const {
  if (!socket_) return QStringLiteral("no connection");
  switch (socket_->error()) {
    case QAbstractSocket::ConnectionRefusedError:
      return QStringLiteral("no server there (connection refused)");
    case QAbstractSocket::HostNotFoundError:
      return QStringLiteral("no such host");
    case QAbstractSocket::SocketTimeoutError:
      return QStringLiteral("no answer (timed out)");
    default:
      break;
  }
  const QString detail = socket_->errorString();
  // The handshake's errors (an HTTP server answering, a bad upgrade) come from QtWebSockets.
  if (detail.contains(QStringLiteral("handshake"), Qt::CaseInsensitive) ||
      detail.contains(QStringLiteral("http"), Qt::CaseInsensitive) ||
      detail.contains(QStringLiteral("upgrade"), Qt::CaseInsensitive)) {
    return QStringLiteral("not a WebSocket server (%1)").arg(detail);
  }
  return detail.isEmpty() ? QStringLiteral("the connection closed") : detail;
}

void RobotConnection::onConnected() {
  const QString chosen = socket_->subprotocol();
  bool ours = false;
  for (const std::string& name : apfm::bag::FoxgloveClientProtocol::subprotocols()) {
    ours = ours || chosen == QString::fromStdString(name);
  }
  if (!ours) {
    QStringList names;
    for (const std::string& name : apfm::bag::FoxgloveClientProtocol::subprotocols()) {
      names << QString::fromStdString(name);
    }
    const QString line =
        source_ +
        QStringLiteral(": the server refused the subprotocols %1%2")
            .arg(names.join(QStringLiteral(" and ")),
                 chosen.isEmpty() ? QString() : QStringLiteral(" (it chose %1)").arg(chosen));
    if (!ever_connected_) {
      fail(line);
    } else {
      emit warning(line);
      socket_->abort();
    }
    return;
  }
  if (ever_connected_) {
    std::lock_guard lock(mutex_);
    ++counts_.reconnects;
  }
  backoff_ms_ = 250;
  setState(State::kConnected, QStringLiteral("connected to %1 (%2)").arg(source_, chosen));
}

void RobotConnection::onDisconnected() {
  if (stopping_ || state_ == State::kFailed) return;
  if (!ever_connected_) {
    fail(source_ + QStringLiteral(": ") + socketProblem());
    return;
  }
  scheduleReconnect();
}

void RobotConnection::scheduleReconnect() {
  if (reconnect_timer_.isActive() || stopping_) return;
  setState(State::kReconnecting, QStringLiteral("connection to %1 lost (%2); retrying in %3 s")
                                     .arg(source_, socketProblem())
                                     .arg(backoff_ms_ / 1000.0, 0, 'f', 2));
  reconnect_timer_.start(backoff_ms_);
  backoff_ms_ = std::min(backoff_ms_ * 2, kMaxBackoffMs);
}

void RobotConnection::send(const std::vector<std::string>& texts) {
  for (const std::string& text : texts) socket_->sendTextMessage(QString::fromStdString(text));
}

void RobotConnection::fail(const QString& line) {
  if (state_ == State::kFailed) return;
  stopping_ = true;
  scan_wait_timer_.stop();
  reconnect_timer_.stop();
  if (socket_) {
    socket_->disconnect(this);
    socket_->abort();
  }
  if (recording_) recording_->discard();
  recording_.reset();
  setState(State::kFailed, line);
  emit failed(line);
}

void RobotConnection::setState(State state, const QString& text) {
  state_ = state;
  emit stateChanged(state, text);
}

void RobotConnection::onText(const QString& text) {
  try {
    const QByteArray utf8 = text.toUtf8();
    send(protocol_.onText(
        std::string_view(utf8.constData(), static_cast<std::size_t>(utf8.size()))));
  } catch (const apfm::Error& e) {
    if (!ever_connected_) {
      fail(QString::fromUtf8(e.what()));
    } else {
      emit warning(QString::fromUtf8(e.what()));
      socket_->abort();
    }
    return;
  }
  if (protocol_.scanChannel()) {
    ever_connected_ = true;
    scan_wait_timer_.stop();
  }
  {
    std::lock_guard lock(mutex_);
    counts_.refused = protocol_.refused();
  }
}

void RobotConnection::onBinary(const QByteArray& data) {
  const std::int64_t arrived_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                      std::chrono::steady_clock::now().time_since_epoch())
                                      .count();
  apfm::bag::FoxgloveMessage message;
  try {
    message = protocol_.onBinary(std::span(reinterpret_cast<const std::byte*>(data.constData()),
                                           static_cast<std::size_t>(data.size())));
  } catch (const apfm::Error& e) {
    fail(QString::fromUtf8(e.what()));
    return;
  }
  {
    std::lock_guard lock(mutex_);
    ++counts_.messages;
    counts_.refused = protocol_.refused();
  }
  using Kind = apfm::bag::FoxgloveMessage::Kind;
  if (message.kind == Kind::kOdometry) {
    poses_.push_back({message.stamp_ns, message.pose_world});
    // Odometry comes in order almost always; one that does not goes into its place.
    std::inplace_merge(poses_.begin(), poses_.end() - 1, poses_.end(),
                       [](const auto& a, const auto& b) { return a.t_ns < b.t_ns; });
    if (last_ns_) {
      const auto old = std::find_if(poses_.begin(), poses_.end(), [&](const auto& p) {
        return p.t_ns >= *last_ns_ - kKeptOdometryNs;
      });
      // Keep one before the window so that a pose can still be taken at its start.
      if (old - poses_.begin() > 1) poses_.erase(poses_.begin(), old - 1);
    }
    if (recording_) {
      try {
        recording_->addRaw(message.channel->topic, message.channel->schema_name,
                           message.channel->schema, message.stamp_ns, message.payload);
      } catch (const apfm::Error& e) {
        emit warning(QString::fromUtf8(e.what()));
      }
    }
    release(false);
  } else if (message.kind == Kind::kScan) {
    addScan(message, arrived_ns);
  }
}

void RobotConnection::addScan(const apfm::bag::FoxgloveMessage& message, std::int64_t arrived_ns) {
  if (last_ns_ && message.stamp_ns <= *last_ns_) {
    // Sent again (after a reconnect, a bridge may resend the last ones): the timeline has it. Out
    // of order: its place in the timeline is past, so it is dropped.
    const bool again = std::find(recent_stamps_.begin(), recent_stamps_.end(), message.stamp_ns) !=
                       recent_stamps_.end();
    if (!again) countDropped();
    return;
  }
  if (recording_) {
    try {
      recording_->addRaw(message.channel->topic, message.channel->schema_name,
                         message.channel->schema, message.stamp_ns, message.payload);
    } catch (const apfm::Error& e) {
      emit warning(QString::fromUtf8(e.what()));
    }
  }
  if (!start_ns_) start_ns_ = message.stamp_ns;
  last_ns_ = message.stamp_ns;
  constexpr std::size_t kRecentStamps = 256;
  if (recent_stamps_.size() < kRecentStamps) {
    recent_stamps_.push_back(message.stamp_ns);
  } else {
    recent_stamps_[recent_next_] = message.stamp_ns;
    recent_next_ = (recent_next_ + 1) % kRecentStamps;
  }
  HeldScan held;
  held.stamp_ns = message.stamp_ns;
  held.frame.scan = message.scan;
  held.frame.time_s = static_cast<double>(message.stamp_ns - *start_ns_) * 1e-9;
  // The odometry so far (the last pose): the window shows the frame now, and is told the
  // interpolated pose when the odometry after the scan has come (release).
  held.frame.pose_world = apfm::bag::poseAt(poses_, message.stamp_ns);
  if (planner_) {
    try {
      apfm::Solution solution;
      held.frame = apfm::resolveFrame(held.frame, *planner_, solution);
    } catch (const apfm::Error& e) {
      {
        std::lock_guard lock(mutex_);
        ++counts_.refused;
      }
      emit warning(source_ + QStringLiteral(": ") + QString::fromUtf8(e.what()));
      return;
    }
  }
  bool was_empty = false;
  {
    std::lock_guard lock(mutex_);
    held.frame_number = counts_.frames++;
    if (feeds_window_) {
      was_empty = pending_.empty() && pending_poses_.empty();
      // The window solves the frame it shows itself: its scan, time and pose, not the fields
      // (ten times the scan), so that frames waiting for a busy window cost little.
      apfm::Frame light;
      light.scan = held.frame.scan;
      light.time_s = held.frame.time_s;
      light.pose_world = held.frame.pose_world;
      pending_.push_back(std::move(light));
      pending_arrived_ns_.push_back(arrived_ns);
    }
  }
  if (was_empty) emit framesReady();
  held_.push_back(std::move(held));
  release(false);
}

void RobotConnection::release(bool all) {
  // A scan's pose is interpolated as a bag's is (bag::poseAt) once the odometry after its stamp
  // came; it waits no longer than the next scan, nor without an odometry channel.
  const bool odometry = protocol_.odomChannel() != nullptr;
  std::size_t done = 0;
  for (; done < held_.size(); ++done) {
    HeldScan& held = held_[done];
    const bool last = done + 1 == held_.size();
    const bool pose_known = !poses_.empty() && poses_.back().t_ns >= held.stamp_ns;
    if (!all && odometry && last && !pose_known) break;
    finishFrame(held);
  }
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(done));
}

void RobotConnection::finishFrame(HeldScan& held) {
  const std::optional<apfm::Pose2D> pose = apfm::bag::poseAt(poses_, held.stamp_ns);
  const bool moved = pose.has_value() != held.frame.pose_world.has_value() ||
                     (pose && (pose->x_m != held.frame.pose_world->x_m ||
                               pose->y_m != held.frame.pose_world->y_m ||
                               pose->yaw_rad != held.frame.pose_world->yaw_rad));
  held.frame.pose_world = pose;
  if (recording_) {
    try {
      recording_->addFrame(held.frame, *start_ns_);
    } catch (const apfm::Error& e) {
      countDropped();
      emit warning(QString::fromUtf8(e.what()));
    }
  }
  if (!moved || !feeds_window_) return;
  bool was_empty = false;
  {
    std::lock_guard lock(mutex_);
    was_empty = pending_.empty() && pending_poses_.empty();
    pending_poses_.push_back(PoseFix{held.frame_number, pose});
  }
  if (was_empty) emit framesReady();
}

void RobotConnection::stop() {
  stopping_ = true;
  reconnect_timer_.stop();
  scan_wait_timer_.stop();
  if (socket_) {
    socket_->disconnect(this);
    socket_->close();
  }
  release(true);
  finishRecording();
  if (state_ != State::kFailed) setState(State::kStopped, QStringLiteral("disconnected"));
}

void RobotConnection::setParameters(const apfm::Parameters& params) {
  try {
    params.validate();
    params_ = params;
    planner_ = apfm::makePlanner(params_);
  } catch (const apfm::Error& e) {
    emit warning(QString::fromUtf8(e.what()));
  }
}

void RobotConnection::setRecording(const QString& path) {
  finishRecording();
  if (path.isEmpty()) return;
  try {
    recording_ = std::make_unique<RobotRecording>(path.toStdString(), params_);
  } catch (const apfm::Error& e) {
    emit recordingDone(path, 0, QString::fromUtf8(e.what()));
  }
}

void RobotConnection::finishRecording() {
  if (!recording_) return;
  const QString path = QString::fromStdString(recording_->path());
  const auto frames = static_cast<std::uint64_t>(recording_->frames());
  QString error;
  try {
    recording_->finish();
  } catch (const apfm::Error& e) {
    error = QString::fromUtf8(e.what());
  }
  recording_.reset();
  emit recordingDone(path, frames, error);
}

}  // namespace apfm::plotter
