// `apfm-plotter --connect URL --record OUT --for S` against a Foxglove WebSocket server on
// 127.0.0.1: the protocol library's own server (@foxglove/ws-protocol, tests/npm/
// foxglove_test_server.js) replaying a bag the reference writer wrote. The recording must be
// what the server sent (scans, stamps, poses), with both subprotocol names, across a server that
// goes away and comes back, with bad messages among the good; every error is one line, exit 2,
// nothing written. No timed assertion: waits only bound a test that would otherwise hang.
#include <QChartView>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLineSeries>
#include <QProcess>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>
#include <cmath>
#include <nlohmann/json.hpp>

#include "apfm/bag/bag_run.h"
#include "apfm/bag/mcap_reader.h"
#include "apfm/bag/run_reader.h"
#include "live/robot_controller.h"
#include "main_window.h"
#include "panels/room_panel.h"
#include "panels/series_panel.h"
#include "run_model.h"

namespace {

const QString kBags = QStringLiteral(APFM_NPM_BAGS_DIR);

/// The test server, killed when the test ends.
class TestServer {
 public:
  explicit TestServer(const QStringList& args) {
    process_.setProgram(QStringLiteral(APFM_NODE_EXE));
    // --exit-with-stdin: should this test crash, its server goes too (an orphan would hold
    // ctest's output pipe open until the test's timeout).
    process_.setArguments(
        QStringList{QStringLiteral(APFM_TEST_SERVER_JS), QStringLiteral("--exit-with-stdin")} +
        args);
    process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process_.start();
    QByteArray line;
    while (process_.waitForReadyRead(30000)) {
      line += process_.readAll();
      if (line.contains('\n')) break;
    }
    if (line.startsWith("PORT ")) port_ = line.mid(5).trimmed().toInt();
  }
  ~TestServer() {
    process_.kill();
    process_.waitForFinished(10000);
  }
  int port() const { return port_; }
  QString url() const { return QStringLiteral("ws://127.0.0.1:%1").arg(port_); }

 private:
  QProcess process_;
  int port_ = 0;
};

struct Result {
  int code = -1;
  QString out, err;
};

Result runPlotter(const QStringList& args) {
  QProcess plotter;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  // Qt's own warning about a missing runtime folder is not the program's line.
  static QTemporaryDir runtime;
  QFile::setPermissions(runtime.path(),
                        QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
  env.insert(QStringLiteral("XDG_RUNTIME_DIR"), runtime.path());
  plotter.setProcessEnvironment(env);
  plotter.start(QStringLiteral(APFM_PLOTTER_EXE), args);
  Result r;
  if (!plotter.waitForFinished(90000)) {
    plotter.kill();
    plotter.waitForFinished();
    return r;
  }
  r.code = plotter.exitStatus() == QProcess::NormalExit ? plotter.exitCode() : -1;
  r.out = QString::fromUtf8(plotter.readAllStandardOutput());
  r.err = QString::fromUtf8(plotter.readAllStandardError());
  return r;
}

/// A JSON recording writes no return as the sensor's range_max (formats.md), an MCAP as +inf.
bool sameReading(double a, double b, double range_max) {
  return (std::isnan(a) && (std::isnan(b) || b == range_max)) || a == b;
}

/// The recording at `out` holds the bag's frames: the same scans (REP 117 applied alike), stamps
/// and poses (the odometry's at each scan's stamp, as the bag path interpolates it).
void compareWithBag(const QString& out, const QString& bag) {
  const apfm::Run sent = apfm::bag::loadRun(bag.toStdString());
  const apfm::Run got = apfm::bag::loadRun(out.toStdString());
  QCOMPARE(got.frames.size(), sent.frames.size());
  QVERIFY(got.start_time_ns.has_value());
  QCOMPARE(*got.start_time_ns, *sent.start_time_ns);
  apfm::Frame a_buf, b_buf;
  for (std::size_t i = 0; i < sent.frames.size(); ++i) {
    const apfm::Frame& a = sent.frameAt(i, a_buf);
    const apfm::Frame& b = got.frameAt(i, b_buf);
    QVERIFY2(a.time_s && b.time_s && std::abs(*a.time_s - *b.time_s) < 1e-9,
             qPrintable(QStringLiteral("frame %1: time").arg(i)));
    QVERIFY(a.scan && b.scan);
    QCOMPARE(b.scan->ranges_m.size(), a.scan->ranges_m.size());
    QVERIFY(std::abs(b.scan->angle_min_rad - a.scan->angle_min_rad) < 1e-6);
    QVERIFY(std::abs(b.scan->increment_rad - a.scan->increment_rad) < 1e-9);
    for (std::size_t k = 0; k < a.scan->ranges_m.size(); ++k) {
      QVERIFY2(
          sameReading(static_cast<float>(a.scan->ranges_m[k]),
                      static_cast<float>(b.scan->ranges_m[k]), a.scan->range_max_m.value_or(-1.0)),
          qPrintable(QStringLiteral("frame %1 beam %2").arg(i).arg(k)));
    }
    QCOMPARE(b.pose_world.has_value(), a.pose_world.has_value());
    if (a.pose_world) {
      QVERIFY2(std::abs(a.pose_world->x_m - b.pose_world->x_m) < 1e-9 &&
                   std::abs(a.pose_world->y_m - b.pose_world->y_m) < 1e-9 &&
                   std::abs(a.pose_world->yaw_rad - b.pose_world->yaw_rad) < 1e-9,
               qPrintable(QStringLiteral("frame %1: pose").arg(i)));
    }
    // Solved when received: the recording has the fields.
    QVERIFY(!b.total.empty());
  }
}

nlohmann::json summaryOf(const Result& r) {
  const QStringList lines = r.out.trimmed().split(QLatin1Char('\n'));
  if (lines.size() != 1) return {};
  return nlohmann::json::parse(lines.front().toStdString(), nullptr, false);
}

/// A port nothing listens on (one just freed).
int freePort() {
  QTcpServer probe;
  probe.listen(QHostAddress::LocalHost, 0);
  return probe.serverPort();
}

}  // namespace

class RobotTest : public QObject {
  Q_OBJECT

 private slots:
  void recordsJsonOverTheOldSubprotocol();
  void recordsMcapOverTheNewSubprotocol();
  void keepsEveryFrameAcrossAReconnect();
  void refusesBadMessagesAndCountsThem();
  void choosesTheScanTopicAsForBags();
  void errorsAreOneLineAndWriteNothing_data();
  void errorsAreOneLineAndWriteNothing();
  void usageErrors();
  void theWindowShowsTheRobotLive();
  void theSeriesShowTheLastMinutesWhileFollowing();
  void theLiveBenchReportsLatencyStallsAndMemory();

 private:
  QTemporaryDir dir_;
};

void RobotTest::recordsJsonOverTheOldSubprotocol() {
  const QString bag = kBags + QStringLiteral("/scans_zstd.mcap");
  TestServer server(
      {QStringLiteral("--bag"), bag, QStringLiteral("--subprotocol"), QStringLiteral("websocket")});
  QVERIFY(server.port() > 0);
  const QString out = dir_.filePath(QStringLiteral("old.json"));
  const Result r =
      runPlotter({QStringLiteral("--connect"), server.url(), QStringLiteral("--record"), out,
                  QStringLiteral("--for"), QStringLiteral("4")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const nlohmann::json summary = summaryOf(r);
  QCOMPARE(summary.value("frames", -1), 20);
  QCOMPARE(summary.value("dropped", -1), 0);
  QCOMPARE(summary.value("reconnects", -1), 0);
  QCOMPARE(summary.value("refused", -1), 0);
  QCOMPARE(QString::fromStdString(summary.value("out", std::string())), out);
  compareWithBag(out, bag);
  QVERIFY(!QFileInfo::exists(out + QStringLiteral(".journal")));
}

void RobotTest::recordsMcapOverTheNewSubprotocol() {
  const QString bag = kBags + QStringLiteral("/scans_zstd.mcap");
  TestServer server(
      {QStringLiteral("--bag"), bag, QStringLiteral("--subprotocol"), QStringLiteral("sdk")});
  QVERIFY(server.port() > 0);
  const QString out = dir_.filePath(QStringLiteral("new.mcap"));
  const Result r =
      runPlotter({QStringLiteral("--connect"), server.url(), QStringLiteral("--record"), out,
                  QStringLiteral("--for"), QStringLiteral("4")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QCOMPARE(summaryOf(r).value("frames", -1), 20);
  compareWithBag(out, bag);
  QVERIFY(!QFileInfo::exists(out + QStringLiteral(".journal")));

  // The robot's own messages as received, byte for byte, beside the layout's.
  auto messages = [](const QString& path, const std::string& topic) {
    apfm::bag::McapReader reader(path.toStdString());
    std::vector<bool> wanted(reader.info().topics.size(), false);
    for (std::size_t i = 0; i < wanted.size(); ++i)
      wanted[i] = reader.info().topics[i].name == topic;
    std::vector<std::vector<std::byte>> out_messages;
    reader.readMessages(
        wanted,
        [&](const apfm::bag::BagMessage& m) {
          out_messages.emplace_back(m.data.begin(), m.data.end());
        },
        {}, nullptr);
    return out_messages;
  };
  QCOMPARE(messages(out, "/robot/scan"), messages(bag, "/scan"));
  const auto odom = messages(bag, "/odom");
  QVERIFY(!odom.empty());
  QCOMPARE(messages(out, "/robot/odom"), odom);

  // The official reader takes it: container, CRCs, every message decoded by its schema.
  QProcess validate;
  validate.start(QStringLiteral(APFM_NODE_EXE),
                 {QStringLiteral(APFM_NPM_DIR "/validate_mcap.mjs"), out});
  QVERIFY(validate.waitForFinished(60000));
  QVERIFY2(validate.exitCode() == 0, validate.readAllStandardOutput().constData());
}

void RobotTest::keepsEveryFrameAcrossAReconnect() {
  const QString bag = kBags + QStringLiteral("/scans_zstd.mcap");
  TestServer server({QStringLiteral("--bag"), bag, QStringLiteral("--drop-after"),
                     QStringLiteral("8"), QStringLiteral("--down-ms"), QStringLiteral("1000")});
  QVERIFY(server.port() > 0);
  const QString out = dir_.filePath(QStringLiteral("reconnect.mcap"));
  const Result r =
      runPlotter({QStringLiteral("--connect"), server.url(), QStringLiteral("--record"), out,
                  QStringLiteral("--for"), QStringLiteral("8")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const nlohmann::json summary = summaryOf(r);
  QCOMPARE(summary.value("frames", -1), 20);
  QCOMPARE(summary.value("reconnects", -1), 1);
  compareWithBag(out, bag);
}

void RobotTest::refusesBadMessagesAndCountsThem() {
  const QString bag = kBags + QStringLiteral("/scans_zstd.mcap");
  // Among the good scans: after the 5th, the 4th sent again (a duplicate: no frame, no drop) and
  // a copy stamped 1 ns after it (out of order: older than the 5th, so dropped).
  TestServer server({QStringLiteral("--bag"), bag, QStringLiteral("--bad"),
                     QStringLiteral("--out-of-order"), QStringLiteral("5")});
  QVERIFY(server.port() > 0);
  const QString out = dir_.filePath(QStringLiteral("bad.json"));
  const Result r =
      runPlotter({QStringLiteral("--connect"), server.url(), QStringLiteral("--record"), out,
                  QStringLiteral("--for"), QStringLiteral("4")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  const nlohmann::json summary = summaryOf(r);
  // Not JSON, JSON without op, a 5-byte binary, a subscription never made, the cut scan; the
  // unknown opcode is a message of a capability not asked for, ignored.
  QCOMPARE(summary.value("refused", -1), 5);
  QCOMPARE(summary.value("frames", -1), 20);
  // Dropped: decoded, but no frame of the output (the window adds those it did not draw).
  QCOMPARE(summary.value("dropped", -1), 1);
  compareWithBag(out, bag);
}

void RobotTest::choosesTheScanTopicAsForBags() {
  const QString bag = kBags + QStringLiteral("/two_scan_topics.mcap");
  TestServer server({QStringLiteral("--bag"), bag});
  QVERIFY(server.port() > 0);
  const QString out = dir_.filePath(QStringLiteral("rear.json"));
  const Result r =
      runPlotter({QStringLiteral("--connect"), server.url(), QStringLiteral("--scan-topic"),
                  QStringLiteral("/scan_rear"), QStringLiteral("--record"), out,
                  QStringLiteral("--for"), QStringLiteral("3")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QCOMPARE(summaryOf(r).value("frames", -1), 5);
}

void RobotTest::errorsAreOneLineAndWriteNothing_data() {
  QTest::addColumn<QStringList>("server");  // empty: no server at all
  QTest::addColumn<QStringList>("extra");
  QTest::addColumn<QString>("words");
  const QString scans = kBags + QStringLiteral("/scans_zstd.mcap");
  QTest::newRow("no server") << QStringList{} << QStringList{}
                             << QStringLiteral("no server there (connection refused)");
  QTest::newRow("plain http") << QStringList{QStringLiteral("--plain-http")} << QStringList{}
                              << QStringLiteral("not a WebSocket server");
  QTest::newRow("not foxglove") << QStringList{QStringLiteral("--not-foxglove")} << QStringList{}
                                << QStringLiteral("not a Foxglove WebSocket server");
  QTest::newRow("subprotocol refused")
      << QStringList{QStringLiteral("--bag"), scans, QStringLiteral("--subprotocol"),
                     QStringLiteral("other")}
      << QStringList{}
      << QStringLiteral("refused the subprotocols foxglove.sdk.v1 and foxglove.websocket.v1");
  QTest::newRow("no laserscan in 5 s")
      << QStringList{QStringLiteral("--bag"), scans, QStringLiteral("--only"),
                     QStringLiteral("/odom")}
      << QStringList{} << QStringLiteral("no sensor_msgs/msg/LaserScan topic on the server");
  QTest::newRow("several laserscans")
      << QStringList{QStringLiteral("--bag"), kBags + QStringLiteral("/two_scan_topics.mcap")}
      << QStringList{} << QStringLiteral("several sensor_msgs/msg/LaserScan topics");
  QTest::newRow("scan topic of another type")
      << QStringList{QStringLiteral("--bag"), scans}
      << QStringList{QStringLiteral("--scan-topic"), QStringLiteral("/odom")}
      << QStringLiteral("topic /odom is a nav_msgs/msg/Odometry");
}

void RobotTest::errorsAreOneLineAndWriteNothing() {
  QFETCH(QStringList, server);
  QFETCH(QStringList, extra);
  QFETCH(QString, words);
  std::unique_ptr<TestServer> running;
  QString url = QStringLiteral("ws://127.0.0.1:%1").arg(freePort());
  if (!server.isEmpty()) {
    running = std::make_unique<TestServer>(server);
    QVERIFY(running->port() > 0);
    url = running->url();
  }
  const QString out = dir_.filePath(QStringLiteral("error_%1.mcap").arg(QTest::currentDataTag()));
  const Result r =
      runPlotter(QStringList{QStringLiteral("--connect"), url, QStringLiteral("--record"), out,
                             QStringLiteral("--for"), QStringLiteral("20")} +
                 extra);
  QCOMPARE(r.code, 2);
  QVERIFY(r.out.isEmpty());
  const QStringList lines = r.err.trimmed().split(QLatin1Char('\n'));
  QCOMPARE(lines.size(), 1);
  QVERIFY2(lines.front().startsWith(url), qPrintable(lines.front()));
  QVERIFY2(lines.front().contains(words), qPrintable(lines.front()));
  QVERIFY(!QFileInfo::exists(out));
  QVERIFY(!QFileInfo::exists(out + QStringLiteral(".journal")));
  // No temporary file of the atomic writer either.
  QCOMPARE(QDir(dir_.path()).entryList({QStringLiteral("*error_*")}, QDir::Files), QStringList{});
}

void RobotTest::usageErrors() {
  for (const auto& [args, words] : std::vector<std::pair<QStringList, QString>>{
           {{QStringLiteral("--record"), QStringLiteral("x.json")},
            QStringLiteral("--record applies to --connect URL")},
           {{QStringLiteral("--connect"), QStringLiteral("http://robot:8765"),
             QStringLiteral("--for"), QStringLiteral("1")},
            QStringLiteral("starts with ws://")},
           {{QStringLiteral("--connect"), QStringLiteral("ws://robot"), QStringLiteral("--for"),
             QStringLiteral("soon")},
            QStringLiteral("--for: 'soon' is not a number of seconds")},
           {{QStringLiteral("--connect"), QStringLiteral("ws://robot"), QStringLiteral("--record"),
             QStringLiteral("x.csv"), QStringLiteral("--for"), QStringLiteral("1")},
            QStringLiteral("a recording is named .json or .mcap")}}) {
    const Result r = runPlotter(args);
    QCOMPARE(r.code, 2);
    QVERIFY2(r.err.contains(words), qPrintable(r.err));
    QCOMPARE(r.err.trimmed().split(QLatin1Char('\n')).size(), 1);
  }
}

void RobotTest::theWindowShowsTheRobotLive() {
  using apfm::plotter::MainWindow;
  using apfm::plotter::RobotController;
  const QString bag = kBags + QStringLiteral("/scans_zstd.mcap");
  // The robot goes away after 8 scans and comes back: the window reconnects, the frames stay.
  TestServer server({QStringLiteral("--bag"), bag, QStringLiteral("--drop-after"),
                     QStringLiteral("8"), QStringLiteral("--down-ms"), QStringLiteral("500")});
  QVERIFY(server.port() > 0);
  MainWindow window;
  window.show();
  const QString out = dir_.filePath(QStringLiteral("window.mcap"));
  QSignalSpy done(window.robot(), &RobotController::recordingDone);
  window.robot()->connectTo(server.url(), {}, {}, out);
  QVERIFY(window.robot()->isConnected());
  QTRY_COMPARE_WITH_TIMEOUT(window.model()->frameCount(), 20, 60000);
  // Following: the newest frame shown, solved with the Parameters dock's values.
  QVERIFY(window.robot()->follows());
  QCOMPARE(window.model()->currentIndex(), 19);
  QVERIFY(!window.model()->currentSeries().total.isEmpty());
  QVERIFY(window.model()->currentSeries().safe_angle_deg.has_value());
  QTRY_VERIFY_WITH_TIMEOUT(window.robot()->statusText().contains(QStringLiteral("reconnects 1")),
                           10000);
  // Scrubbing back stops following; Follow returns to the newest frame.
  window.model()->setCurrentIndex(3);
  QVERIFY(!window.robot()->follows());
  QCOMPARE(window.model()->currentIndex(), 3);
  window.robot()->setFollow(true);
  QCOMPARE(window.model()->currentIndex(), 19);
  // The timeline's times are the robot's stamps from the first scan, across the reconnect.
  const apfm::Run sent = apfm::bag::loadRun(bag.toStdString());
  for (std::size_t i = 0; i < sent.frames.size(); ++i) {
    QVERIFY(std::abs(*window.model()->run().frames[i].time_s - *sent.frames[i].time_s) < 1e-9);
  }
  window.robot()->disconnectFromRobot();
  QVERIFY(!window.robot()->isConnected());
  QCOMPARE(done.count(), 1);
  QVERIFY2(done[0][2].toString().isEmpty(), qPrintable(done[0][2].toString()));
  QCOMPARE(done[0][1].toULongLong(), 20ull);
  QCOMPARE(window.model()->frameCount(), 20);
  compareWithBag(out, bag);
  // The scans are kept as a bag's are, float32 in the model's store, and read back exactly.
  const apfm::Run& live = window.model()->run();
  QCOMPARE(live.scans.size(), std::size_t{20});
  apfm::Frame a_buf, b_buf;
  for (std::size_t i = 0; i < sent.frames.size(); ++i) {
    QVERIFY(!live.frames[i].scan);
    const apfm::Frame& a = sent.frameAt(i, a_buf);
    const apfm::Frame& b = live.frameAt(i, b_buf);
    QVERIFY(a.scan && b.scan);
    QCOMPARE(b.scan->ranges_m.size(), a.scan->ranges_m.size());
    for (std::size_t k = 0; k < a.scan->ranges_m.size(); ++k) {
      QVERIFY(sameReading(a.scan->ranges_m[k], b.scan->ranges_m[k], -1.0));
    }
    QCOMPARE(b.scan->range_max_m, a.scan->range_max_m);
  }
  // Each frame was shown at once with the odometry's last pose, then given the one interpolated
  // at its stamp: the poses are the bag's.
  for (std::size_t i = 0; i < sent.frames.size(); ++i) {
    QCOMPARE(live.frames[i].pose_world.has_value(), sent.frames[i].pose_world.has_value());
    if (!sent.frames[i].pose_world) continue;
    QVERIFY2(std::abs(live.frames[i].pose_world->x_m - sent.frames[i].pose_world->x_m) < 1e-9 &&
                 std::abs(live.frames[i].pose_world->yaw_rad - sent.frames[i].pose_world->yaw_rad) <
                     1e-9,
             qPrintable(QStringLiteral("frame %1: pose").arg(i)));
  }
  // Scrubbed back after the session, the frame shown has its scan and is solved.
  window.model()->setCurrentIndex(4);
  QVERIFY(window.model()->currentFrame()->scan.has_value());
  QVERIFY(!window.model()->currentSeries().total.isEmpty());
}

void RobotTest::theSeriesShowTheLastMinutesWhileFollowing() {
  using apfm::plotter::MainWindow;
  const QString bag = kBags + QStringLiteral("/scans_zstd.mcap");  // 20 scans, 0.1 s apart
  TestServer server({QStringLiteral("--bag"), bag});
  QVERIFY(server.port() > 0);
  MainWindow window;
  window.show();
  // The Series' tab in front (behind the Forces it holds its lines back until shown).
  QDockWidget* dock = window.findChild<QDockWidget*>(QStringLiteral("seriesDock"));
  QVERIFY(dock);
  dock->raise();
  window.robot()->setSeriesSpanS(0.5);
  window.robot()->connectTo(server.url());
  QTRY_COMPARE_WITH_TIMEOUT(window.model()->frameCount(), 20, 60000);
  apfm::plotter::SeriesPanel* series = window.seriesPanel();
  QVERIFY(series->isOnScreen());
  // The room says no more what it said while the session had no frame (open a file).
  QVERIFY2(!window.roomPanel()->hintText().contains(QLatin1String("File")),
           qPrintable(window.roomPanel()->hintText()));
  // The last batch is taken at the next display frame.
  QTRY_VERIFY(!series->linesStale());
  const int safe = apfm::plotter::SeriesPanel::SafeAngle;
  // Following: the last 0.5 s, frames 14 (1.4 s) to 19 (1.9 s), on the axis and in the line.
  QCOMPARE(series->recentSpanS(), 0.5);
  QCOMPARE(series->firstShownFrame(), 14);
  auto* x_axis =
      qobject_cast<QValueAxis*>(series->metricView(safe)->chart()->axes(Qt::Horizontal).front());
  QVERIFY(x_axis);
  // A live run has times: the x axis is in seconds (frame k at its time).
  QVERIFY(series->xInSeconds());
  QCOMPARE(x_axis->min(), series->xOfFrame(14));
  QCOMPARE(x_axis->max(), series->xOfFrame(19));
  QCOMPARE(series->runSeries(safe, 0)->points().front().x(), series->xOfFrame(14));
  QCOMPARE(series->runSeries(safe, 0)->points().back().x(), series->xOfFrame(19));
  // Scrubbed back: the whole session; Follow again: the last 0.5 s.
  window.model()->setCurrentIndex(2);
  QVERIFY(!window.robot()->follows());
  QCOMPARE(series->firstShownFrame(), 0);
  QCOMPARE(x_axis->min(), series->xOfFrame(0));
  QCOMPARE(series->runSeries(safe, 0)->points().front().x(), series->xOfFrame(0));
  window.robot()->setFollow(true);
  QCOMPARE(series->firstShownFrame(), 14);
  // Not live any more: the whole session.
  window.robot()->disconnectFromRobot();
  QCOMPARE(series->recentSpanS(), 0.0);
  QCOMPARE(series->firstShownFrame(), 0);
  QCOMPARE(x_axis->min(), series->xOfFrame(0));
}

void RobotTest::theLiveBenchReportsLatencyStallsAndMemory() {
  // The synthetic robot, faster than real time: 40 scans of 360 beams, stamps 0.1 s apart.
  TestServer server({QStringLiteral("--synthetic"), QStringLiteral("10,360"),
                     QStringLiteral("--speed"), QStringLiteral("4"), QStringLiteral("--count"),
                     QStringLiteral("40")});
  QVERIFY(server.port() > 0);
  const Result r = runPlotter({QStringLiteral("--connect"), server.url(),
                               QStringLiteral("--bench-live"), QStringLiteral("40")});
  QVERIFY2(r.code == 0, qPrintable(r.err));
  QMap<QString, QString> values;
  for (const QString& line : r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
    values.insert(line.section(QLatin1Char(' '), 0, 0), line.section(QLatin1Char(' '), 1));
  }
  QCOMPARE(values.value(QStringLiteral("frames")).section(QLatin1Char(' '), 0, 0),
           QStringLiteral("40"));
  QCOMPARE(values.value(QStringLiteral("scans_stored")), QStringLiteral("40"));
  // At least the last frame was drawn and timed; every figure is there and a number.
  QVERIFY(values.value(QStringLiteral("drawn")).section(QLatin1Char(' '), 0, 0).toInt() >= 1);
  for (const char* key : {"latency_median_ms", "latency_p95_ms", "latency_max_ms", "stall_max_ms",
                          "frames_own_kb", "rss_peak_kb", "memory_ratio", "memory_ratio_anon"}) {
    bool ok = false;
    const double value = values.value(QString::fromLatin1(key)).toDouble(&ok);
    QVERIFY2(ok && value > 0.0, key);
  }
  // 40 scans of 360 float32 readings: 56 kB and their geometry, times and poses.
  const int own_kb = values.value(QStringLiteral("frames_own_kb")).toInt();
  QVERIFY2(own_kb >= 40 * 360 * 4 / 1024 && own_kb < 40 * 360 * 8 / 1024, qPrintable(r.out));
}

QTEST_MAIN(RobotTest)
#include "robot_test.moc"
