#include <QChartView>
#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>
#include <vector>

#include "apfm/eval/evaluator.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/room_generator.h"
#include "export/export_command.h"
#include "results/results_window.h"

namespace apfm::plotter {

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
    const QStringList files =
        w.exportCharts(out.path(), QSize(800, 500),
                       {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("pdf")});
    QCOMPARE(files.size(), 9);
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

  void headlessExportWritesTheCharts() {
    QTemporaryDir out;
    ExportOptions options;
    options.input = csv_;
    options.export_dir = out.filePath("charts");
    options.formats = {"png", "pdf"};
    options.size = QSize(700, 420);
    QString out_text, err_text;
    QTextStream out_stream(&out_text), err_stream(&err_text);
    QCOMPARE(runExport(options, out_stream, err_stream), 0);
    const QStringList listed = out_text.split('\n', Qt::SkipEmptyParts);
    QCOMPARE(listed.size(), 6);
    QCOMPARE(QDir(options.export_dir).entryList(QDir::Files).size(), 6);  // nothing else
    QVERIFY(listed.contains(QDir(options.export_dir).filePath("results_success.png")));
    QCOMPARE(QImage(QDir(options.export_dir).filePath("results_success.png")).size(),
             QSize(700, 420));
    QFile pdf(QDir(options.export_dir).filePath("results_min_clearance.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    QVERIFY(pdf.read(5) == "%PDF-");

    // What a results table has not: frames, a report, a CSV of its own. Exit 2, nothing written.
    for (const auto& change : std::vector<std::function<void(ExportOptions&)>>{
             [](ExportOptions& o) { o.frames = "0"; },
             [](ExportOptions& o) { o.report_path = "r.pdf"; },
             [](ExportOptions& o) {
               o.formats = {"png", "csv"};
             },
             [this](ExportOptions& o) { o.input = dir_.filePath("no_such.csv"); }}) {
      ExportOptions bad = options;
      bad.export_dir = out.filePath("bad");
      change(bad);
      err_text.clear();
      QCOMPARE(runExport(bad, out_stream, err_stream), 2);
      QVERIFY2(err_text.startsWith("apfm-plotter: ") && err_text.count('\n') == 1,
               qPrintable(err_text));
      QVERIFY(!QFileInfo::exists(bad.export_dir));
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

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::ResultsTest)
#include "results_test.moc"
