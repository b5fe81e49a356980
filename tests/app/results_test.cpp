#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QHeaderView>
#include <QImage>
#include <QLineEdit>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>
#include <filesystem>
#include <functional>
#include <vector>

#include "apfm/bag/run_reader.h"
#include "apfm/eval/benchmark.h"
#include "apfm/eval/benchmark_replay.h"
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
    QCOMPARE(files.size(), 12);  // outcomes, success by difficulty, efficiency, clearance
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
    QCOMPARE(listed.size(), 8);
    QCOMPARE(QDir(options.export_dir).entryList(QDir::Files).size(), 8);  // nothing else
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

  // BARN's results: per world and method, status and score; sorted by a click on a header,
  // filtered by typing and by the method list; a double click on a run that was not recorded
  // rebuilds it from its world and the protocol and opens it.
  void barnResultsSortFilterAndReplay() {
    namespace fs = std::filesystem;
    const fs::path barn = fs::path(APFM_SAMPLES_DIR) / "benchmarks" / "barn";
    const fs::path worlds = fs::path(dir_.filePath("barn_worlds").toStdString());
    fs::create_directories(worlds);
    for (const char* name :
         {"world_0.world", "world_25.world", "world_250.world", "optimal_paths.csv"}) {
      fs::copy_file(barn / name, worlds / name);
    }
    const auto protocol = apfm::eval::Benchmark::load("barn");
    const std::vector<std::string> methods = {"laplace", "apf"};
    std::map<std::string, apfm::Parameters> per_method;
    for (const auto& m : methods) per_method[m] = protocol.parametersFor(m, nlohmann::json(), "");
    auto rooms = apfm::eval::loadRoomDir(worlds.string(), per_method["laplace"]);
    for (auto& room : rooms) protocol.prepare(room);
    apfm::eval::Evaluator evaluator(methods, per_method["laplace"], 2);
    evaluator.setMethodParameters(per_method);
    auto rows = evaluator.run(rooms);
    protocol.score(rows, protocol.readReference(worlds.string(), nullptr), nullptr);
    const QString csv = dir_.filePath("barn_results/barn.csv");
    QVERIFY(QDir().mkpath(QFileInfo(csv).path()));
    apfm::eval::writeResultsCsv(csv.toStdString(), rows);
    apfm::eval::BenchmarkReplay replay;
    replay.benchmark = "barn";
    replay.rooms = worlds.string();
    replay.writeFor(csv.toStdString());

    ResultsWindow w(csv);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.isBenchmark());
    auto* view = w.findChild<QTableView*>("runsTable");
    QVERIFY(view);
    QCOMPARE(w.shownRuns(), 6);
    auto columnNamed = [&](const QString& name) {
      for (int c = 0; c < view->model()->columnCount(); ++c) {
        if (view->model()->headerData(c, Qt::Horizontal).toString() == name) return c;
      }
      return -1;
    };
    QVERIFY(columnNamed("score") >= 0);
    for (int i = 0; i < w.shownRuns(); ++i) {
      const auto& r = w.rows()[static_cast<std::size_t>(w.rowShownAt(i))];
      QVERIFY(r.score.has_value());
      QCOMPARE(view->model()->index(i, 3).data().toString(), QString::fromStdString(r.status));
    }

    // A click on a header sorts by that column, as numbers; a second click turns the order
    // round. Steps differ from run to run, so their order says the sort is numeric.
    QHeaderView* header = view->horizontalHeader();
    auto clickHeader = [&](int column) {
      QTest::mouseClick(
          header->viewport(), Qt::LeftButton, {},
          QPoint(header->sectionViewportPosition(column) + header->sectionSize(column) / 2,
                 header->height() / 2));
    };
    auto sortedAsShown = [&](const std::function<double(const apfm::eval::RunMetrics&)>& value) {
      std::vector<double> v;
      for (int i = 0; i < w.shownRuns(); ++i) {
        v.push_back(value(w.rows()[static_cast<std::size_t>(w.rowShownAt(i))]));
      }
      return header->sortIndicatorOrder() == Qt::AscendingOrder
                 ? std::is_sorted(v.begin(), v.end())
                 : std::is_sorted(v.rbegin(), v.rend());
    };
    const std::vector<std::pair<QString, std::function<double(const apfm::eval::RunMetrics&)>>>
        sorts = {{"score", [](const apfm::eval::RunMetrics& r) { return *r.score; }},
                 {"steps", [](const apfm::eval::RunMetrics& r) { return double(r.steps); }}};
    for (const auto& [name, value] : sorts) {
      const int column = columnNamed(name);
      clickHeader(column);
      QCOMPARE(header->sortIndicatorSection(), column);
      QVERIFY2(sortedAsShown(value), qPrintable(name));
      const Qt::SortOrder first_order = header->sortIndicatorOrder();
      clickHeader(column);
      QVERIFY(header->sortIndicatorOrder() != first_order);
      QVERIFY2(sortedAsShown(value), qPrintable(name));
    }

    // Typing a world's name and choosing a method narrow the table.
    auto* room_filter = w.findChild<QLineEdit*>("roomFilter");
    QVERIFY(room_filter);
    QTest::keyClicks(room_filter, "world_25");
    QCOMPARE(w.shownRuns(), 4);  // world_25 and world_250, two methods each
    QTest::keyClick(room_filter, Qt::Key_0);
    QCOMPARE(w.shownRuns(), 2);
    auto* method_filter = w.findChild<QComboBox*>("methodFilter");
    QVERIFY(method_filter);
    method_filter->setFocus();
    QTest::keyClick(method_filter, Qt::Key_Down);  // "all" -> the first method
    QCOMPARE(w.shownRuns(), 1);
    const int shown = w.rowShownAt(0);
    QCOMPARE(w.rows()[static_cast<std::size_t>(shown)].room, std::string("world_250"));
    QCOMPARE(w.rows()[static_cast<std::size_t>(shown)].method,
             method_filter->currentText().toStdString());

    // Nothing was recorded: a double click rebuilds the run and opens it.
    QVERIFY(w.recordingFor(shown).isEmpty());
    QSignalSpy opened(&w, &ResultsWindow::openRequested);
    const QPoint cell = view->visualRect(view->model()->index(0, 0)).center();
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, cell);
    QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, cell);
    QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, 60000);
    const QString path = opened.first().first().toString();
    QVERIFY2(QFileInfo::exists(path), qPrintable(path));
    const apfm::Run run = apfm::bag::loadRun(path.toStdString());
    const auto& row = w.rows()[static_cast<std::size_t>(shown)];
    QVERIFY(run.meta.has_value());
    QCOMPARE(run.meta->status, row.status);
    QCOMPARE(static_cast<int>(run.frames.size()), row.steps);
    QVERIFY(w.statusBar()->currentMessage().isEmpty());  // the rebuilt run is the CSV's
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
