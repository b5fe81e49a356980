#include <QDir>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "apfm/error.h"
#include "export/export_command.h"
#include "export/export_options.h"
#include "export/frame_list.h"
#include "test_support.h"
#include "theme.h"

namespace apfm::plotter {

namespace {

const QString kPaperRun = QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json");
const QString kPaperNode = QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json");

struct Outcome {
  int code = -1;
  QString out;
  QString err;
};

Outcome exportWith(const ExportOptions& options) {
  Outcome outcome;
  QTextStream out(&outcome.out);
  QTextStream err(&outcome.err);
  outcome.code = runExport(options, out, err);
  return outcome;
}

/// Plots of `file` into `dir`, every panel, the defaults otherwise.
ExportOptions exportOf(const QString& file, const QTemporaryDir& dir) {
  ExportOptions options;
  options.input = file;
  options.export_dir = dir.path();
  return options;
}

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

/// A CSV cell as a number; NaN for an empty cell.
double cell(const QString& text) {
  return text.isEmpty() ? std::nan("") : std::strtod(text.toUtf8().constData(), nullptr);
}

/// Everything the CSV rows hold, keyed by its first column.
QList<QStringList> csvRows(const QString& path, const QString& header) {
  const QStringList lines =
      QString::fromUtf8(readAll(path)).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  if (lines.isEmpty() || lines.front() != header) return {};
  QList<QStringList> rows;
  for (qsizetype i = 1; i < lines.size(); ++i) rows << lines[i].split(QLatin1Char(','));
  return rows;
}

QStringList filesIn(const QString& dir) {
  return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
}

}  // namespace

/// The headless exporter and the report: every format from the samples, the numbers of the CSV
/// against the file itself, errors that leave no file, and the paper's documented pipeline
/// (`apfm simulate` then `--report`).
class ExportTest : public QObject {
  Q_OBJECT

 private slots:
  void frameLists();
  void exportsImages_data();
  void exportsImages();
  void exportsVectorFiles_data();
  void exportsVectorFiles();
  void csvHoldsTheFileValues_data();
  void csvHoldsTheFileValues();
  void badInputWritesNothing_data();
  void badInputWritesNothing();
  void programRunsWithoutDisplay();
  void reportOfASimulatedRun();
};

void ExportTest::frameLists() {
  QCOMPARE(parseFrameList(QStringLiteral("0,15,27"), 28), (std::vector<int>{0, 15, 27}));
  QCOMPARE(parseFrameList(QStringLiteral("12-14,3"), 28), (std::vector<int>{3, 12, 13, 14}));
  QCOMPARE(parseFrameList(QStringLiteral("all"), 3), (std::vector<int>{0, 1, 2}));
  QCOMPARE(paperFrames(28), (std::vector<int>{0, 15, 27}));
  QCOMPARE(paperFrames(1), (std::vector<int>{0}));
  for (const char* bad : {"", "x", "3-1", "28", "-1", "1,,2", "2-"}) {
    QVERIFY_THROWS_EXCEPTION(apfm::Error, parseFrameList(QString::fromLatin1(bad), 28));
  }
  QCOMPARE(parseSize(QStringLiteral("640x480")), QSize(640, 480));
  for (const char* bad : {"640", "0x480", "ax3", "640x480x2", "20000x10"}) {
    QVERIFY_THROWS_EXCEPTION(apfm::Error, parseSize(QString::fromLatin1(bad)));
  }
  QVERIFY_THROWS_EXCEPTION(
      apfm::Error, parseNameList(QStringLiteral("--format"), QStringLiteral("png,gif"), {"png"}));
}

void ExportTest::exportsImages_data() {
  QTest::addColumn<QString>("file");
  QTest::newRow("recording") << kPaperRun;
  QTest::newRow("paper node") << kPaperNode;
}

void ExportTest::exportsImages() {
  QFETCH(QString, file);
  QTemporaryDir dir;
  ExportOptions options = exportOf(file, dir);
  options.frames = QStringLiteral("0,2");
  options.size = QSize(640, 400);
  const Outcome outcome = exportWith(options);
  QVERIFY2(outcome.code == 0, qPrintable(outcome.err));
  const QStringList listed = outcome.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  QCOMPARE(listed.size(), 6);
  QCOMPARE(listed.front(), QDir(dir.path()).filePath(QStringLiteral("frame_0000_scan.png")));
  QCOMPARE(filesIn(dir.path()).size(), 6);  // no temporary left over

  const Theme theme = Theme::light();
  const QList<QPair<QString, QList<QColor>>> expected{
      {QStringLiteral("scan"), {theme.scan}},
      {QStringLiteral("forces"), {theme.repulsive, theme.total}},
      {QStringLiteral("room"), {theme.obstacle_points}}};
  for (const auto& [panel, colours] : expected) {
    const QString path = QDir(dir.path()).filePath(QStringLiteral("frame_0002_%1.png").arg(panel));
    QVERIFY(listed.contains(path));
    const QImage image(path);
    QCOMPARE(image.size(), QSize(640, 400));
    QVERIFY2(inkPixels(image, image.rect(), theme.plot_background) > 2000,
             qPrintable(panel + QStringLiteral(": blank")));
    for (const QColor& colour : colours) {
      QVERIFY2(hasColour(image, colour), qPrintable(panel + QLatin1Char(' ') + colour.name()));
    }
  }
}

void ExportTest::exportsVectorFiles_data() { exportsImages_data(); }

void ExportTest::exportsVectorFiles() {
  QFETCH(QString, file);
  QTemporaryDir dir;
  ExportOptions options = exportOf(file, dir);
  options.frames = QStringLiteral("1");
  options.formats = {QStringLiteral("svg"), QStringLiteral("pdf")};
  const Outcome outcome = exportWith(options);
  QVERIFY2(outcome.code == 0, qPrintable(outcome.err));
  QCOMPARE(filesIn(dir.path()).size(), 6);
  for (const QString panel : {"scan", "forces", "room"}) {
    const QString stem = QDir(dir.path()).filePath(QStringLiteral("frame_0001_") + panel);
    const QByteArray svg = readAll(stem + QStringLiteral(".svg"));
    QXmlStreamReader xml(svg);
    int paths = 0;
    while (!xml.atEnd()) {
      if (xml.readNext() == QXmlStreamReader::StartElement &&
          (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline"))) {
        ++paths;
      }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY2(paths > 5, qPrintable(panel + QStringLiteral(": the SVG draws nothing")));
    QVERIFY(QSvgRenderer(svg).isValid());
    const QByteArray pdf = readAll(stem + QStringLiteral(".pdf"));
    QVERIFY(pdf.startsWith("%PDF-"));
    QVERIFY(pdf.trimmed().endsWith("%%EOF"));
  }
}

void ExportTest::csvHoldsTheFileValues_data() { exportsImages_data(); }

void ExportTest::csvHoldsTheFileValues() {
  QFETCH(QString, file);
  const nlohmann::json doc = readJson(file);
  QTemporaryDir dir;
  ExportOptions options = exportOf(file, dir);
  options.formats = {QStringLiteral("csv")};
  options.panels = {QStringLiteral("forces"), QStringLiteral("scan"), QStringLiteral("room")};
  const Outcome outcome = exportWith(options);
  QVERIFY2(outcome.code == 0, qPrintable(outcome.err));
  const int frames = static_cast<int>(doc["forces"].size());
  QCOMPARE(filesIn(dir.path()).size(), 2 * frames);  // the room has no table

  for (int f = 0; f < frames; ++f) {
    const QString tag =
        QDir(dir.path()).filePath(QStringLiteral("frame_%1_").arg(f, 4, 10, QLatin1Char('0')));
    const QList<QStringList> rows = csvRows(tag + QStringLiteral("forces.csv"),
                                            QStringLiteral("angle_deg,repulsive,attractive,total"));
    QVERIFY(!rows.isEmpty());
    const nlohmann::json& frame = doc["forces"][static_cast<std::size_t>(f)];
    const char* keys[] = {"repulsive", "attractive", "total"};
    std::size_t values = 0;
    for (int k = 0; k < 3; ++k) {
      for (const nlohmann::json& sample : frame[keys[k]]) {
        const double angle = sample["angle"].get<double>();
        const double magnitude = sample["magnitude"].get<double>();
        const auto row = std::find_if(rows.begin(), rows.end(), [&](const QStringList& r) {
          return r.size() == 4 && cell(r[0]) == angle;
        });
        QVERIFY2(row != rows.end(), qPrintable(QString::number(angle)));
        QCOMPARE(cell((*row)[k + 1]), magnitude);  // exactly, not fuzzily
        ++values;
      }
    }
    // No value the file lacks: the filled cells are exactly the file's samples.
    std::size_t filled = 0;
    for (const QStringList& r : rows) {
      for (int k = 1; k < 4; ++k) filled += r[k].isEmpty() ? 0 : 1;
    }
    QCOMPARE(filled, values);

    const QList<QStringList> scan =
        csvRows(tag + QStringLiteral("scan.csv"), QStringLiteral("angle_deg,range"));
    const nlohmann::json& samples = doc["lidar"][static_cast<std::size_t>(f)]["samples"];
    QCOMPARE(static_cast<std::size_t>(scan.size()), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const QStringList& r = scan[static_cast<qsizetype>(i)];
      QCOMPARE(cell(r[0]), samples[i]["angle"].get<double>());
      if (samples[i]["distance"].is_null()) {
        QVERIFY(r[1].isEmpty());
      } else {
        QCOMPARE(cell(r[1]), samples[i]["distance"].get<double>());
      }
    }
  }
}

void ExportTest::badInputWritesNothing_data() {
  QTest::addColumn<QStringList>("arguments");
  QTest::addColumn<QString>("message");
  QTest::newRow("frames backwards") << QStringList{"--frames", "3-1", kPaperNode} << "--frames";
  QTest::newRow("frame past the end") << QStringList{"--frames", "0,99", kPaperNode} << "99";
  QTest::newRow("not a frame") << QStringList{"--frames", "one", kPaperNode} << "--frames";
  QTest::newRow("unknown format") << QStringList{"--format", "png,gif", kPaperNode} << "gif";
  QTest::newRow("unknown panel") << QStringList{"--panels", "map", kPaperNode} << "map";
  QTest::newRow("bad size") << QStringList{"--size", "big", kPaperNode} << "--size";
  QTest::newRow("missing file") << QStringList{QStringLiteral(APFM_SAMPLES_DIR "/none.json")}
                                << "none.json";
  QTest::newRow("not a forces file")
      << QStringList{QStringLiteral(APFM_SAMPLES_DIR "/params/paper.json")} << "paper.json";
}

void ExportTest::badInputWritesNothing() {
  QFETCH(QStringList, arguments);
  QFETCH(QString, message);
  QTemporaryDir dir;
  const QString out = QDir(dir.path()).filePath(QStringLiteral("plots"));
  QProcess plotter;
  plotter.start(QStringLiteral(APFM_PLOTTER_EXE), QStringList{"--export", out} + arguments);
  QVERIFY(plotter.waitForFinished(60000));
  QCOMPARE(plotter.exitStatus(), QProcess::NormalExit);
  QCOMPARE(plotter.exitCode(), 2);
  // Qt itself may warn (no XDG_RUNTIME_DIR...): the program's own words are one line.
  const QStringList own = QString::fromUtf8(plotter.readAllStandardError())
                              .split(QLatin1Char('\n'))
                              .filter(QRegularExpression(QStringLiteral("^apfm-plotter: ")));
  QCOMPARE(own.size(), 1);
  QVERIFY2(own.front().contains(message), qPrintable(own.front()));
  QVERIFY(plotter.readAllStandardOutput().isEmpty());
  QVERIFY(filesIn(dir.path()).isEmpty());
  QVERIFY(!QDir(out).exists());
}

void ExportTest::programRunsWithoutDisplay() {
  QTemporaryDir dir;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"}) {
    env.remove(QString::fromLatin1(name));
  }
  QProcess plotter;
  plotter.setProcessEnvironment(env);
  plotter.start(QStringLiteral(APFM_PLOTTER_EXE),
                {"--export", dir.path(), "--frames", "0-1", "--panels", "forces", "--format",
                 "png,csv", "--size", "500x300", kPaperNode});
  QVERIFY(plotter.waitForFinished(60000));
  QVERIFY2(plotter.exitCode() == 0, plotter.readAllStandardError().constData());
  const QStringList listed = QString::fromUtf8(plotter.readAllStandardOutput())
                                 .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
  const QDir out(dir.path());
  QCOMPARE(
      listed,
      (QStringList{out.filePath("frame_0000_forces.png"), out.filePath("frame_0000_forces.csv"),
                   out.filePath("frame_0001_forces.png"), out.filePath("frame_0001_forces.csv")}));
  QCOMPARE(QImage(out.filePath("frame_0001_forces.png")).size(), QSize(500, 300));
}

void ExportTest::reportOfASimulatedRun() {
  QTemporaryDir dir;
  const QString run = QDir(dir.path()).filePath(QStringLiteral("run.json"));
  QProcess simulate;
  simulate.start(QStringLiteral(APFM_CLI_EXE),
                 {"simulate", "--room", APFM_SAMPLES_DIR "/rooms/paper_room.json", "--params",
                  APFM_SAMPLES_DIR "/params/paper.json", "--out", run});
  QVERIFY(simulate.waitForFinished(120000));
  QVERIFY2(simulate.exitCode() == 0, simulate.readAllStandardError().constData());

  ExportOptions options;
  options.input = run;
  options.report_path = QDir(dir.path()).filePath(QStringLiteral("report.pdf"));
  Outcome outcome = exportWith(options);
  QVERIFY2(outcome.code == 0, qPrintable(outcome.err));
  QCOMPARE(outcome.out.trimmed(), options.report_path);
  const QByteArray pdf = readAll(options.report_path);
  QVERIFY(pdf.startsWith("%PDF-"));
  QVERIFY(pdf.trimmed().endsWith("%%EOF"));
  // The run and its trajectory, then the rows of the three frames (first, middle, last): more
  // than one page, fewer than a page a frame.
  const qsizetype pages =
      pdf.count("/Type /Page\n") + pdf.count("/Type /Page\r") + pdf.count("/Type /Page ");
  QVERIFY2(pages >= 2 && pages <= 3, qPrintable(QString::number(pages)));

  options.report_path = QDir(dir.path()).filePath(QStringLiteral("report.html"));
  options.frames = QStringLiteral("0,15");
  outcome = exportWith(options);
  QVERIFY2(outcome.code == 0, qPrintable(outcome.err));
  const QString page = QString::fromUtf8(readAll(options.report_path));
  for (const char* image :
       {"report_room.png", "report_frame_0000_scan.png", "report_frame_0015_forces.png"}) {
    QVERIFY2(page.contains(QString::fromLatin1(image)), image);
    QVERIFY(!QImage(QDir(dir.path()).filePath(QString::fromLatin1(image))).isNull());
  }
  QVERIFY(page.contains(QStringLiteral("Figure 3. Frame 15 / ")));
  QVERIFY(page.contains(QStringLiteral("The safe direction")));
  QVERIFY(page.contains(QStringLiteral("End status: ")));
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::ExportTest)
#include "export_test.moc"
