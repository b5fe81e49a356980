#include "live/robot_record_command.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTextStream>
#include <QTimer>
#include <nlohmann/json.hpp>

#include "apfm/error.h"
#include "error_line.h"
#include "live/robot_connection.h"
#include "plotter_command_line.h"
#include "signal_quitter.h"

namespace apfm::plotter {

int runRobotRecordCommand(const PlotterCommandLine& command_line, QTextStream& out,
                          QTextStream& err) {
  QUrl url;
  try {
    url = RobotConnection::parseUrl(command_line.connectUrl());
  } catch (const apfm::Error& e) {
    err << errorLine("apfm-plotter: " + QString::fromUtf8(e.what())) << Qt::endl;
    return 2;
  }
  apfm::bag::TopicChoice topics{command_line.scanTopic().toStdString(),
                                command_line.odomTopic().toStdString()};
  RobotConnection connection(url, topics, apfm::Parameters{});
  connection.setFeedsWindow(false);
  const QString record = command_line.recordPath().isEmpty()
                             ? QString()
                             : QFileInfo(command_line.recordPath()).absoluteFilePath();
  if (!record.isEmpty()) connection.setRecording(record);

  // The application's own loop, so that quit() (SIGTERM, SIGINT: SignalQuitter) ends it too.
  QObject* loop = QCoreApplication::instance();
  QString failure;
  QString record_error;
  QObject::connect(&connection, &RobotConnection::failed, loop, [&](const QString& line) {
    failure = line;
    QCoreApplication::quit();
  });
  QObject::connect(&connection, &RobotConnection::recordingDone, loop,
                   [&](const QString&, std::uint64_t, const QString& error) {
                     if (!error.isEmpty()) record_error = error;
                   });
  QObject::connect(&connection, &RobotConnection::warning, loop,
                   [&err](const QString& line) { err << errorLine(line) << Qt::endl; });
  // SIGTERM and Ctrl+C end the recording as the end of --for does: OUT is still written.
  SignalQuitter quitter;
  QTimer::singleShot(static_cast<int>(command_line.connectSeconds() * 1000.0), loop,
                     [] { QCoreApplication::quit(); });
  QTimer::singleShot(0, &connection, &RobotConnection::start);
  QCoreApplication::exec();
  if (!failure.isEmpty()) {
    err << errorLine(failure) << Qt::endl;
    return 2;
  }
  connection.stop();
  const RobotConnection::Counts counts = connection.counts();
  if (counts.frames == 0) {
    // No frame: the recording had nothing to write (nor a journal, opened by the first frame).
    err << url.toString() << ": no LaserScan message received in " << command_line.connectSeconds()
        << " s; nothing written" << Qt::endl;
    return 2;
  }
  if (!record_error.isEmpty()) {
    err << errorLine(record_error) << Qt::endl;
    return 2;
  }
  nlohmann::json summary = {
      {"frames", counts.frames},
      {"dropped", counts.dropped},
      {"refused", counts.refused},
      {"reconnects", counts.reconnects},
      {"out", record.isEmpty() ? nlohmann::json() : nlohmann::json(record.toStdString())}};
  out << QString::fromStdString(summary.dump()) << Qt::endl;
  return 0;
}

}  // namespace apfm::plotter
