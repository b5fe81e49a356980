#include <QLineSeries>
#include <QScatterSeries>
#include <QTemporaryDir>
#include <QTest>

#include "apfm/bag/recording_file.h"
#include "apfm/method_registry.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/room_file.h"
#include "main_window.h"
#include "panels/forces_panel.h"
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
};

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

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::SeriesTest)
#include "series_test.moc"
