#include <QChartView>
#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include "apfm/eval/evaluator.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/room_generator.h"
#include "results/results_window.h"

using apfm::plotter::ResultsWindow;

class ResultsTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    // A small real evaluation, with its recordings kept beside the CSV as --record does.
    const auto rooms = apfm::eval::RoomGenerator("mixed", 4).generate(0, 3);
    apfm::eval::Evaluator evaluator({"laplace", "apf"}, apfm::Parameters{}, 2);
    evaluator.setRecordDir(dir_.filePath("runs").toStdString());
    rows_ = evaluator.run(rooms);
    csv_ = dir_.filePath("results.csv");
    apfm::eval::writeResultsCsv(csv_.toStdString(), rows_);
  }

  void showsEveryRunAndFindsItsRecording() {
    ResultsWindow w(csv_);
    QCOMPARE(w.rows().size(), rows_.size());
    for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
      QVERIFY(
          w.rows()[static_cast<std::size_t>(i)].sameOutcome(rows_[static_cast<std::size_t>(i)]));
      QVERIFY2(QFileInfo::exists(w.recordingFor(i)), qPrintable(w.recordingFor(i)));
      QVERIFY(QFileInfo::exists(w.roomFor(i)));
    }
  }

  void exportsChartsThatAreNotBlank() {
    ResultsWindow w(csv_);
    QTemporaryDir out;
    out.setAutoRemove(qEnvironmentVariableIsEmpty("APFM_KEEP_EXPORT"));
    const QStringList files = w.exportCharts(out.path(), QSize(800, 500), true);
    QCOMPARE(files.size(), 6);
    for (const QString& f : files) {
      QVERIFY2(QFileInfo(f).size() > 1000, qPrintable(f));
      if (!f.endsWith(".png")) continue;
      const QImage image(f);
      QCOMPARE(image.size(), QSize(800, 500));
      // Bars, boxes and text draw in colours other than the white background.
      int coloured = 0;
      for (int y = 0; y < image.height(); y += 4) {
        for (int x = 0; x < image.width(); x += 4)
          coloured += image.pixel(x, y) != qRgb(255, 255, 255);
      }
      QVERIFY2(coloured > 500, qPrintable(f));
    }
  }

  void aBadFileIsAnErrorNotAWindow() {
    const QString bad = dir_.filePath("bad.csv");
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("not,a,results,file\n");
    f.close();
    QVERIFY_THROWS_EXCEPTION(std::exception, ResultsWindow{bad});
  }

 private:
  QTemporaryDir dir_;
  QString csv_;
  std::vector<apfm::eval::RunMetrics> rows_;
};

QTEST_MAIN(ResultsTest)
#include "results_test.moc"
