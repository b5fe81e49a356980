#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QDockWidget>
#include <QLineSeries>
#include <QMainWindow>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>
#include <cmath>

#include "apfm/bag/recording_file.h"
#include "apfm/method_registry.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/room_file.h"
#include "export/plot_renderer.h"
#include "main_window.h"
#include "panels/forces_panel.h"
#include "panels/off_thread_series_item.h"
#include "panels/scan_panel.h"
#include "panels/series_panel.h"
#include "run_model.h"
#include "test_support.h"

namespace apfm::plotter {

/// The plots hold exactly the numbers of the file: every sample, every frame.
class SeriesTest : public QObject {
  Q_OBJECT

 private slots:
  void everySampleOpens_data();
  void everySampleOpens();
  void paperNodeFileWithOneAttractiveSample();
  void bothAngleConventionsPlotTheSame();
  void execPlannersFieldsAndDebugFromMcap();
  void aHiddenSeriesCatchesUpWhenShownOrDrawn();
  void aSeriesTabbedBehindADockIsHeldBackUntilRaised();
  void linesAreDrawnOffTheGuiThreadAndListed();
  void anExportOfALiveRunIsFilled();
  void liveAppendsGiveTheLinesOfAFullRefill();
};

namespace {

/// Frame `i` of a robot followed live: a 90-beam scan that changes frame by frame, 0.1 s apart.
apfm::Frame liveFrame(int i) {
  apfm::Frame frame;
  apfm::Scan scan;
  scan.angle_min_rad = -M_PI;
  scan.increment_rad = 2.0 * M_PI / 90.0;
  scan.range_max_m = 6.0;
  for (int b = 0; b < 90; ++b) {
    scan.ranges_m.push_back(b % 30 < 4 ? 0.8 + 0.3 * std::sin(0.4 * i + b) : 4.0 + 0.01 * i);
  }
  frame.scan = scan;
  frame.time_s = 0.1 * i;
  frame.pose_world = apfm::Pose2D{0.05 * i, 0.0, 0.01 * i};
  return frame;
}

/// An empty run of the default parameters, as connecting to a robot starts (RobotController).
void startSession(RunModel& model) {
  apfm::Run run;
  run.meta = apfm::RecordingMeta{};
  run.meta->parameters = apfm::Parameters{};
  model.setRun(std::move(run), QStringLiteral("ws://127.0.0.1:8765"));
  model.setParameters(apfm::Parameters{});
}

/// `panel` shown as a window of its own, 900 x 700, and exposed.
bool shownOnItsOwn(QWidget& panel) {
  panel.resize(900, 700);
  panel.show();
  return QTest::qWaitForWindowExposed(&panel);
}

QValueAxis* axisOf(const SeriesPanel& panel, int metric, Qt::Orientation orientation) {
  return qobject_cast<QValueAxis*>(panel.metricView(metric)->chart()->axes(orientation).front());
}

/// Where `panel`'s charts (those its toggles show) differ from a panel filled afresh from the
/// same model: its lines, cursors and axes; empty when they are the same.
QString differenceFromFreshFill(const SeriesPanel& panel) {
  SeriesPanel fresh(panel.model());
  fresh.setRecentSpanS(panel.recentSpanS());
  for (int m = 0; m < SeriesPanel::kMetrics; ++m)
    fresh.setMetricVisible(m, panel.isMetricVisible(m));
  for (int m = 0; m < SeriesPanel::Debug; ++m) {
    if (!panel.isMetricVisible(m)) continue;
    const QString at = QStringLiteral("chart %1: ").arg(m);
    if (!panel.runSeries(m, 0) || !fresh.runSeries(m, 0)) return at + QStringLiteral("no line");
    if (panel.runSeries(m, 0)->points() != fresh.runSeries(m, 0)->points()) {
      return at + QStringLiteral("%1 points, a fresh fill %2")
                      .arg(panel.runSeries(m, 0)->count())
                      .arg(fresh.runSeries(m, 0)->count());
    }
    if (panel.cursorSeries(m)->points() != fresh.cursorSeries(m)->points()) {
      return at + QStringLiteral("the cursor");
    }
    for (const Qt::Orientation o : {Qt::Horizontal, Qt::Vertical}) {
      const QValueAxis* a = axisOf(panel, m, o);
      const QValueAxis* b = axisOf(fresh, m, o);
      if (a->min() != b->min() || a->max() != b->max() || a->tickInterval() != b->tickInterval()) {
        return at + QStringLiteral("axis [%1, %2], a fresh fill [%3, %4]")
                        .arg(a->min())
                        .arg(a->max())
                        .arg(b->min())
                        .arg(b->max());
      }
    }
    if (panel.metricView(m)->isVisibleTo(&panel) != fresh.metricView(m)->isVisibleTo(&fresh)) {
      return at + QStringLiteral("shown or not");
    }
  }
  return {};
}

}  // namespace

void SeriesTest::everySampleOpens_data() {
  QTest::addColumn<QString>("path");
  const QStringList files = sampleForcesFiles();
  QVERIFY2(files.size() >= 2, "the paper-node samples are missing");
  for (const QString& file : files) QTest::newRow(qPrintable(file.section('/', -2))) << file;
}

void SeriesTest::everySampleOpens() {
  QFETCH(QString, path);
  MainWindow window;
  QVERIFY(loadAndWait(window, path));
  const nlohmann::json doc = readJson(path);
  RunModel* model = window.model();
  QCOMPARE(model->frameCount(), static_cast<int>(doc.at("forces").size()));
  const bool has_lidar = doc.contains("lidar");
  ForcesPanel* forces = window.forcesPanel();
  ScanPanel* scan = window.scanPanel();
  for (int i = 0; i < model->frameCount(); ++i) {
    model->setCurrentIndex(i);
    QCOMPARE(model->currentIndex(), i);
    QCOMPARE(forces->repulsiveSeries()->points(), filePoints(doc, i, QStringLiteral("repulsive")));
    QCOMPARE(forces->attractiveSeries()->points(),
             filePoints(doc, i, QStringLiteral("attractive")));
    QCOMPARE(forces->totalSeries()->points(), filePoints(doc, i, QStringLiteral("total")));
    if (has_lidar) {
      QCOMPARE(scan->rangeSeries()->points(), filePoints(doc, i, QStringLiteral("lidar")));
    }
    // The safe direction is marked on the total field.
    QCOMPARE(forces->safeMarkerSeries()->count(), 1);
    const auto& f = doc.at("forces").at(i);
    if (f.contains("safe_angle_deg")) {
      QCOMPARE(forces->safeMarkerSeries()->at(0).x(), f.at("safe_angle_deg").get<double>());
    }
  }
  const double threshold = doc.contains("meta") && doc["meta"].contains("parameters") &&
                                   doc["meta"]["parameters"].contains("threshold")
                               ? doc["meta"]["parameters"]["threshold"].get<double>()
                               : 1.0;
  QCOMPARE(scan->thresholdSeries()->at(0).y(), threshold);
  QCOMPARE(scan->thresholdSeries()->at(1).y(), threshold);
}

void SeriesTest::paperNodeFileWithOneAttractiveSample() {
  // Like the paper's Fig. 3, a frame of the sample has an `attractive` array of one element.
  const QString path = QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_0_359.json");
  const nlohmann::json doc = readJson(path);
  int frame = -1;
  for (std::size_t i = 0; i < doc["forces"].size() && frame < 0; ++i) {
    if (doc["forces"][i]["attractive"].size() == 1) frame = static_cast<int>(i);
  }
  QVERIFY2(frame >= 0, "the sample lost its one-element attractive array");
  MainWindow window;
  QVERIFY(loadAndWait(window, path));
  window.model()->setCurrentIndex(frame);
  QCOMPARE(window.forcesPanel()->attractiveSeries()->points(),
           filePoints(doc, frame, QStringLiteral("attractive")));
  QCOMPARE(window.forcesPanel()->attractiveSeries()->count(), 1);
  QCOMPARE(window.forcesPanel()->totalSeries()->count(), 360);
}

void SeriesTest::bothAngleConventionsPlotTheSame() {
  // The two paper-node samples hold the same scans, once as -179..180 and once as 0..359.
  MainWindow a;
  MainWindow b;
  QVERIFY(loadAndWait(a, QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json")));
  QVERIFY(loadAndWait(b, QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_0_359.json")));
  for (int i : {0, 3}) {
    a.model()->setCurrentIndex(i);
    b.model()->setCurrentIndex(i);
    QCOMPARE(b.forcesPanel()->totalSeries()->points(), a.forcesPanel()->totalSeries()->points());
    QCOMPARE(b.scanPanel()->rangeSeries()->points(), a.scanPanel()->rangeSeries()->points());
    QCOMPARE(b.model()->currentSeries().safe_angle_deg, a.model()->currentSeries().safe_angle_deg);
    QCOMPARE(b.model()->currentSeries().obstacles.size(),
             a.model()->currentSeries().obstacles.size());
  }
}

void SeriesTest::execPlannersFieldsAndDebugFromMcap() {
  // samples/planners/scored_beams.py answers its costs as fields and two debug values; an MCAP
  // recording carries both, and the window draws them as it draws the JSON recording's.
  apfm::sim::Room room;
  room.setWalls(apfm::sim::RoomWalls{8.0, 6.0});
  room.setStart(apfm::Pose2D{-3.0, 0.0, 0.0});
  room.setGoal(Eigen::Vector2d(3.0, 0.0));
  room.addObstacle(std::make_shared<apfm::sim::Cylinder>(Eigen::Vector2d(0.0, 0.2), 0.5));
  apfm::Parameters params;
  apfm::applyMethodWord("exec:/usr/bin/python3 " APFM_SAMPLES_DIR "/planners/scored_beams.py",
                        params);
  params.max_steps = 6;
  params.planner_timeout = 30.0;
  apfm::sim::Navigator nav(room, params);
  nav.run();
  QCOMPARE(static_cast<int>(nav.frames().size()), 6);
  apfm::Run run;
  run.meta = apfm::RecordingMeta{};
  run.meta->parameters = params;
  run.meta->room = apfm::sim::roomToJson(room);
  run.frames = nav.frames();
  QTemporaryDir dir;
  const QString json = dir.filePath(QStringLiteral("run.json"));
  const QString mcap = dir.filePath(QStringLiteral("run.mcap"));
  apfm::bag::writeRecording(json.toStdString(), run);
  apfm::bag::writeRecording(mcap.toStdString(), run);
  MainWindow from_json;
  MainWindow from_mcap;
  QVERIFY(loadAndWait(from_json, json));
  QVERIFY(loadAndWait(from_mcap, mcap));
  for (int i : {0, 5}) {
    from_json.model()->setCurrentIndex(i);
    from_mcap.model()->setCurrentIndex(i);
    const QList<QPointF> a = from_json.forcesPanel()->totalSeries()->points();
    const QList<QPointF> b = from_mcap.forcesPanel()->totalSeries()->points();
    QCOMPARE(a.size(), 360);
    QCOMPARE(b.size(), a.size());
    for (qsizetype k = 0; k < a.size(); ++k) {
      QVERIFY(std::abs(a[k].x() - b[k].x()) < 1e-6);
      QVERIFY(std::abs(a[k].y() - b[k].y()) < 1e-5 * std::max(1.0, std::abs(a[k].y())));
    }
    QCOMPARE(from_mcap.forcesPanel()->repulsiveSeries()->count(), 360);
  }
  // The Series panel plots the debug values, in the planner's order, one point a frame.
  SeriesPanel* series = from_mcap.seriesPanel();
  QVERIFY(series->isMetricVisible(SeriesPanel::Debug));
  QVERIFY(series->runSeries(SeriesPanel::Debug, 0) && series->runSeries(SeriesPanel::Debug, 1));
  QCOMPARE(series->runSeries(SeriesPanel::Debug, 0)->name(), QStringLiteral("best_cost"));
  QCOMPARE(series->runSeries(SeriesPanel::Debug, 1)->name(), QStringLiteral("nearest_m"));
  QCOMPARE(series->runSeries(SeriesPanel::Debug, 0)->count(), 6);
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    QCOMPARE(series->facts().frames[i].debug, run.frames[i].debug);
  }
}

void SeriesTest::aHiddenSeriesCatchesUpWhenShownOrDrawn() {
  // The Series a tab behind another in a shown window, as in the plotter while a robot drives.
  RunModel model;
  startSession(model);
  QTabWidget tabs;
  tabs.addTab(new QWidget, QStringLiteral("front"));
  auto* series = new SeriesPanel(&model);
  tabs.addTab(series, QStringLiteral("series"));
  tabs.resize(900, 700);
  tabs.show();
  QVERIFY(QTest::qWaitForWindowExposed(&tabs));
  for (int i = 0; i < 12; ++i) model.appendFrame(liveFrame(i), true);
  // Hidden: held back, not refilled at every frame.
  QVERIFY(series->linesStale());
  const QLineSeries* line = series->runSeries(SeriesPanel::SafeAngle, 0);
  QVERIFY(!line || line->count() == 0);
  QVERIFY(!differenceFromFreshFill(*series).isEmpty());
  // Shown: the lines of a fresh fill.
  tabs.setCurrentWidget(series);
  QVERIFY(!series->linesStale());
  QCOMPARE(series->runSeries(SeriesPanel::SafeAngle, 0)->count(), 12);
  QString difference = differenceFromFreshFill(*series);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
  // Hidden again, a span of the newest second, then drawn without being shown.
  tabs.setCurrentIndex(0);
  series->setRecentSpanS(1.0);
  for (int i = 12; i < 30; ++i) model.appendFrame(liveFrame(i), true);
  model.setCurrentIndex(25);
  QVERIFY(series->linesStale());
  QVERIFY(!series->renderImage(QSize(700, 600)).isNull());
  QVERIFY(!series->linesStale());
  difference = differenceFromFreshFill(*series);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
}

void SeriesTest::aSeriesTabbedBehindADockIsHeldBackUntilRaised() {
  // As in the plotter: the Series' dock a tab behind another dock. Qt moves such a tab out of
  // the window rather than hiding it (isVisible() stays true), so only what is on screen counts.
  RunModel model;
  startSession(model);
  QMainWindow window;
  window.setCentralWidget(new QWidget);
  auto* front = new QDockWidget(QStringLiteral("front"));
  front->setObjectName(QStringLiteral("frontDock"));
  front->setWidget(new QWidget);
  auto* behind = new QDockWidget(QStringLiteral("series"));
  behind->setObjectName(QStringLiteral("seriesDock"));
  auto* series = new SeriesPanel(&model);
  behind->setWidget(series);
  window.addDockWidget(Qt::LeftDockWidgetArea, front);
  window.addDockWidget(Qt::LeftDockWidgetArea, behind);
  window.tabifyDockWidget(front, behind);
  front->raise();
  window.resize(1000, 800);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QApplication::processEvents();
  QVERIFY(series->isVisible());
  QVERIFY(!series->isOnScreen());
  for (int i = 0; i < 12; ++i) model.appendFrame(liveFrame(i), true);
  QApplication::processEvents();
  QVERIFY(series->linesStale());
  const QLineSeries* line = series->runSeries(SeriesPanel::SafeAngle, 0);
  QVERIFY(!line || line->count() == 0);
  // Its tab clicked: the lines of a fresh fill at once.
  behind->raise();
  QApplication::processEvents();
  QVERIFY(series->isOnScreen());
  QVERIFY(!series->linesStale());
  QCOMPARE(series->runSeries(SeriesPanel::SafeAngle, 0)->count(), 12);
  const QString difference = differenceFromFreshFill(*series);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
  // In front, frames that come are drawn within a display frame.
  for (int i = 12; i < 20; ++i) model.appendFrame(liveFrame(i), true);
  QTRY_VERIFY(!series->linesStale());
  QCOMPARE(series->runSeries(SeriesPanel::SafeAngle, 0)->count(), 20);
}

void SeriesTest::linesAreDrawnOffTheGuiThreadAndListed() {
  // Left in the chart, Qt Charts strokes a whole line at every change of its points or axes:
  // the runs' lines are drawn by the chart's OffThreadSeriesItem, and still listed.
  RunModel model;
  startSession(model);
  SeriesPanel series(&model);
  QVERIFY(shownOnItsOwn(series));
  for (int i = 0; i < 30; ++i) model.appendFrame(liveFrame(i), true);
  series.updateLines();
  QLineSeries* line = series.runSeries(SeriesPanel::SafeAngle, 0);
  QVERIFY(line);
  QChart* chart = series.metricView(SeriesPanel::SafeAngle)->chart();
  QVERIFY(!line->chart());
  QVERIFY(!chart->series().contains(line));
  QVERIFY(OffThreadSeriesItem::drawnSeries(chart).contains(line));
  QVERIFY(OffThreadSeriesItem::listedSeries(chart).contains(line));
  // Drawn: the line's colour is in the chart's pixels.
  const QImage image = series.metricView(SeriesPanel::SafeAngle)->grab().toImage();
  QVERIFY(hasColour(image, line->pen().color()));
  // A comparison's line comes and goes with its run, never left drawn.
  apfm::Run other = model.run();
  model.addComparison(std::move(other), QStringLiteral("other"));
  series.updateLines();
  QCOMPARE(OffThreadSeriesItem::drawnSeries(chart).size(), 2);
  model.removeComparison(0);
  series.updateLines();
  QCOMPARE(OffThreadSeriesItem::drawnSeries(chart).size(), 1);
}

void SeriesTest::anExportOfALiveRunIsFilled() {
  // An export's panels are never shown: a run that grew is drawn whole all the same.
  RunModel model;
  startSession(model);
  PlotRenderer renderer(&model);
  for (int i = 0; i < 25; ++i) model.appendFrame(liveFrame(i), true);
  QVERIFY(!renderer.image(QStringLiteral("series"), QSize(800, 600)).isNull());
  const auto* series = qobject_cast<SeriesPanel*>(renderer.panel(QStringLiteral("series")));
  QVERIFY(series);
  QCOMPARE(series->runSeries(SeriesPanel::SafeAngle, 0)->count(), 25);
  const QString difference = differenceFromFreshFill(*series);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
}

void SeriesTest::liveAppendsGiveTheLinesOfAFullRefill() {
  RunModel model;
  startSession(model);
  SeriesPanel series(&model);
  QVERIFY(shownOnItsOwn(series));
  // The newest 0.75 s while following: old frames leave the line's front as new ones come.
  series.setRecentSpanS(0.75);
  int next = 0;
  for (; next < 3; ++next) model.appendFrame(liveFrame(next), true);
  // On screen, a batch is taken at the next display frame.
  QTRY_VERIFY(!series.linesStale());
  QSignalSpy rebuilt(series.runSeries(SeriesPanel::SafeAngle, 0), &QXYSeries::pointsReplaced);
  for (const int batch : {1, 3, 1, 4, 2, 1, 6, 1}) {
    for (int k = 0; k < batch; ++k, ++next) model.appendFrame(liveFrame(next), true);
    model.setCurrentIndex(next - 1);
    series.updateLines();
    const QString difference = differenceFromFreshFill(series);
    QVERIFY2(difference.isEmpty(),
             qPrintable(QStringLiteral("after frame %1: ").arg(next) + difference));
  }
  QCOMPARE(series.firstShownFrame(), next - 8);
  // Appended to, never rebuilt.
  QCOMPARE(rebuilt.count(), 0);
  // A chart its toggle hid catches up when shown.
  QVERIFY(!series.isMetricVisible(SeriesPanel::Obstacles));
  series.setMetricVisible(SeriesPanel::Obstacles, true);
  const QString difference = differenceFromFreshFill(series);
  QVERIFY2(difference.isEmpty(), qPrintable(difference));
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::SeriesTest)
#include "series_test.moc"
