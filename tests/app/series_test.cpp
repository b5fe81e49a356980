#include <QLineSeries>
#include <QScatterSeries>
#include <QTest>

#include "main_window.h"
#include "panels/forces_panel.h"
#include "panels/scan_panel.h"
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

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::SeriesTest)
#include "series_test.moc"
