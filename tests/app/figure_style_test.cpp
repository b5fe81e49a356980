#include "figure_style.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include "apfm/bag/recording_file.h"
#include "apfm/bag/run_reader.h"
#include "apfm/error.h"
#include "apfm/json_file.h"
#include "apfm/json_path.h"
#include "apfm/run_resolver.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/room_file.h"
#include "export/export_command.h"
#include "export/export_options.h"
#include "run_outcome.h"

namespace apfm::plotter {

namespace {

const QString kPaperRun = QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json");
const QString kStyles = QStringLiteral(APFM_SAMPLES_DIR "/styles/");

QByteArray readAll(const QString& path) {
  QFile file(path);
  return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

QString writeStyle(const QTemporaryDir& dir, const QString& name, const char* json) {
  const QString path = QDir(dir.path()).filePath(name);
  apfm::writeFileAtomic(path.toStdString(), json);
  return path;
}

/// The paper run re-solved with the Gaussian kernel (what `apfm resolve --kernel gaussian`
/// writes), as a recording in `dir`.
QString gaussianResolve(const QTemporaryDir& dir) {
  const apfm::Run in = apfm::bag::loadRun(kPaperRun.toStdString());
  apfm::Parameters params = *in.meta->parameters;
  params.kernel = "gaussian";
  const QString path = QDir(dir.path()).filePath(QStringLiteral("paper_room_gaussian.json"));
  apfm::bag::writeRecording(path.toStdString(),
                            apfm::resolveRun(in, params, kPaperRun.toStdString()));
  return path;
}

int runQuietly(const ExportOptions& options) {
  QString out;
  QString err;
  QTextStream out_stream(&out);
  QTextStream err_stream(&err);
  const int code = runExport(options, out_stream, err_stream);
  if (code != 0) qWarning("%s", qPrintable(err));
  return code;
}

/// `--export` of one panel of frame `frame` of the paper run (compared with `compare`) in
/// `style_path`; returns the file.
QString exportPanel(const QTemporaryDir& dir, const QString& style_path, const QString& panel,
                    const QString& format, int frame = 0, const QStringList& compare = {}) {
  ExportOptions options;
  options.input = kPaperRun;
  options.compare = compare;
  options.export_dir = dir.path();
  options.frames = QString::number(frame);
  options.panels = {panel};
  options.formats = {format};
  options.style_path = style_path;
  options.size_from_style = true;
  QString out;
  QString err;
  QTextStream out_stream(&out);
  QTextStream err_stream(&err);
  if (runExport(options, out_stream, err_stream) != 0) {
    qWarning("%s", qPrintable(err));
    return {};
  }
  return out.trimmed();
}

/// Every number of an SVG attribute `name` ("stroke-width") in the document.
QList<double> attributeNumbers(const QString& svg, const QString& name) {
  QList<double> out;
  const QRegularExpression pattern(name + QStringLiteral("=\"([0-9.]+)"));
  for (auto it = pattern.globalMatch(svg); it.hasNext();) out << it.next().captured(1).toDouble();
  return out;
}

bool containsNear(const QList<double>& values, double wanted, double tolerance) {
  return std::any_of(values.begin(), values.end(),
                     [&](double v) { return std::abs(v - wanted) <= tolerance; });
}

/// The texts drawn in an SVG (tick labels, legend, titles).
QStringList svgTexts(const QString& svg) {
  QStringList out;
  const QRegularExpression pattern(QStringLiteral(">([^<>]+)</text>"));
  for (auto it = pattern.globalMatch(svg); it.hasNext();) out << it.next().captured(1).trimmed();
  return out;
}

int pageCount(const QByteArray& pdf) {
  return static_cast<int>(pdf.count("/Type /Page\n") + pdf.count("/Type /Page\r") +
                          pdf.count("/Type /Page "));
}

}  // namespace

/// Figure styles: their values reach what is drawn (checked in the SVG the exporter writes), the
/// report has one page layout and its own figure numbers, and vector figures stay small.
class FigureStyleTest : public QObject {
  Q_OBJECT

 private slots:
  void shippedStylesRead();
  void badStyleFilesNameTheKey();
  void styleValuesReachTheSvg_data();
  void styleValuesReachTheSvg();
  void fixedAxisRangeReachesTheSvg();
  void forcesVectorFiguresAreSmall_data();
  void forcesVectorFiguresAreSmall();
  void vectorMarkersAreOnePathPerSeries();
  void legendLabelsAreWholeAtPaperWidth();
  void legendBesideThePlotNamesEverySeries_data();
  void legendBesideThePlotNamesEverySeries();
  void outcomeMeasuresAsTheNavigator();
  void comparisonReportTablesAndOverlaysTheRuns();
  void wallAheadEndIgnoresTheLastDirection();
  void reportHasOnePageLayout();
  void captionsAreTheReportsOwn();
};

void FigureStyleTest::shippedStylesRead() {
  for (const char* name : {"screen", "paper", "slides"}) {
    const FigureStyle style = FigureStyle::readFile(kStyles + QLatin1String(name) + ".json");
    QCOMPARE(style.name, QString::fromLatin1(name));
    // What a file says survives a round trip through toJson (the dialog saves that way).
    const FigureStyle again = FigureStyle::fromJson(style.toJson(), "again", FigureStyle{});
    QVERIFY(again.toJson() == style.toJson());
  }
  // The screen sample is the program's own default look.
  QVERIFY(FigureStyle::readFile(kStyles + "screen.json").toJson() ==
          FigureStyle::screen().toJson());
  const FigureStyle paper = FigureStyle::readFile(kStyles + "paper.json");
  QCOMPARE(paper.width_mm, 85.0);
  QCOMPARE(paper.marker_every, 0);
  QCOMPARE(paper.legend_pt, 7.0);
  QVERIFY(paper.formats.contains(QStringLiteral("pdf")));
  // Grayscale-safe: the three fields differ by dash as well as colour.
  QVERIFY(paper.repulsive.dash != paper.attractive.dash);
  QVERIFY(paper.attractive.dash != paper.total.dash);
  QVERIFY(paper.repulsive.dash != paper.total.dash);
}

void FigureStyleTest::badStyleFilesNameTheKey() {
  QTemporaryDir dir;
  const QList<QPair<const char*, const char*>> cases{
      {R"({"font": {"tick_pt": -3}})", "font.tick_pt"},
      {R"({"legend": "middle"})", "legend"},
      {R"({"palette": {"total": "not a colour"}})", "palette.total"},
      {R"({"lines": {"total": {"dash": "wavy"}}})", "lines.total.dash"},
      {R"({"axes": {"forces": {"magnitude": [5, 1]}}})", "axes.forces.magnitude"},
      // Ranges that crashed or hung the plotter (issue 29): beyond +-1e12, an ulp-wide span.
      {R"({"axes": {"forces": {"angle": [-1e20, 1e20]}}})", "axes.forces.angle"},
      {R"({"axes": {"forces": {"magnitude": [1, 1.0000000000000002]}}})", "axes.forces.magnitude"},
      {R"({"axes": {"scan": {"angle": [-1e300, null]}}})", "axes.scan.angle"},
      {R"({"axes": {"room": {"x": [1e9, 1.000000000000001e9]}}})", "axes.room.x"},
      {R"({"markers": {"every": 0}})", "markers.every"},
      {R"({"colour": "red"})", "colour"},
      {R"({"font": )", "line"}};
  for (const auto& [text, where] : cases) {
    const QString path = writeStyle(dir, QStringLiteral("bad.json"), text);
    try {
      FigureStyle::readFile(path);
      QFAIL(text);
    } catch (const apfm::Error& error) {
      const QString message = QString::fromUtf8(error.what());
      QVERIFY2(message.startsWith(path), qPrintable(message));
      QVERIFY2(message.contains(QLatin1String(where)), qPrintable(message));
    }
  }
}

void FigureStyleTest::styleValuesReachTheSvg_data() {
  QTest::addColumn<QString>("style");
  QTest::newRow("paper") << QStringLiteral("paper");
  QTest::newRow("slides") << QStringLiteral("slides");
}

void FigureStyleTest::styleValuesReachTheSvg() {
  QFETCH(QString, style);
  const QString path = kStyles + style + QStringLiteral(".json");
  const FigureStyle s = FigureStyle::readFile(path);
  QTemporaryDir dir;
  const QString file = exportPanel(dir, path, QStringLiteral("forces"), QStringLiteral("svg"), 15);
  QVERIFY(!file.isEmpty());
  const QString svg = QString::fromUtf8(readAll(file));
  // The figure's size: width_mm, and the resolution that maps points to the SVG's units.
  const QRegularExpressionMatch size =
      QRegularExpression(QStringLiteral("width=\"([0-9.]+)mm\"")).match(svg);
  QVERIFY2(size.hasMatch(), qPrintable(svg.left(600)));
  QVERIFY(std::abs(size.captured(1).toDouble() - s.width_mm) < 0.5);
  const QRegularExpressionMatch box =
      QRegularExpression(QStringLiteral("viewBox=\"0 0 ([0-9.]+) ")).match(svg);
  QVERIFY(box.hasMatch());
  const double dpi = box.captured(1).toDouble() / (size.captured(1).toDouble() / 25.4);
  // The palette's colour of each field and the total's line width (points at the SVG's
  // resolution: one SVG unit is one logical pixel).
  for (const QColor& colour : {s.repulsive.color, s.attractive.color, s.total.color}) {
    QVERIFY2(svg.contains(QStringLiteral("stroke=\"%1\"").arg(colour.name())),
             qPrintable(colour.name()));
  }
  QVERIFY2(containsNear(attributeNumbers(svg, QStringLiteral("stroke-width")),
                        FigureStyle::px(s.total.width_pt, dpi), 0.05),
           "the total's line width is not drawn");
  // The font: the family and the tick labels' and legend's sizes (points, in the SVG's units).
  QVERIFY(svg.contains(QStringLiteral("font-family=\"%1\"").arg(s.font_family)));
  const QList<double> sizes = attributeNumbers(svg, QStringLiteral("font-size"));
  QVERIFY2(containsNear(sizes, FigureStyle::px(s.tick_pt, dpi), 0.05), "no text at the tick size");
  QVERIFY2(containsNear(sizes, FigureStyle::px(s.legend_pt, dpi), 0.05),
           "no text at the legend size");
}

void FigureStyleTest::fixedAxisRangeReachesTheSvg() {
  QTemporaryDir dir;
  const QString fixed = writeStyle(
      dir, QStringLiteral("fixed.json"),
      R"({"axes": {"forces": {"magnitude": [0, 250], "angle": [-120, 120]}}, "legend": "none"})");
  const QString file = exportPanel(dir, fixed, QStringLiteral("forces"), QStringLiteral("svg"));
  QVERIFY(!file.isEmpty());
  const QStringList texts = svgTexts(QString::fromUtf8(readAll(file)));
  for (const char* tick : {"250", "200", "-120", "120"}) {
    QVERIFY2(texts.contains(QLatin1String(tick)), qPrintable(texts.join(QLatin1Char('|'))));
  }
  for (const char* gone : {"300", "-180", "180", "repulsive"}) {
    QVERIFY2(!texts.contains(QLatin1String(gone)), gone);
  }
}

void FigureStyleTest::forcesVectorFiguresAreSmall_data() {
  QTest::addColumn<QString>("style");
  QTest::addColumn<QString>("format");
  // Every shipped style, and the defaults (a style file of "{}"): the screen and slides styles
  // draw markers every Nth point, which must be paths in a vector file, not images.
  for (const char* style : {"default", "screen", "paper", "slides"}) {
    for (const char* format : {"pdf", "svg"}) {
      QTest::newRow(qPrintable(QStringLiteral("%1-%2").arg(style, format))) << style << format;
    }
  }
}

void FigureStyleTest::forcesVectorFiguresAreSmall() {
  QFETCH(QString, style);
  QFETCH(QString, format);
  QTemporaryDir dir;
  const QString path = style == QLatin1String("default")
                           ? writeStyle(dir, QStringLiteral("default.json"), "{}")
                           : kStyles + style + QStringLiteral(".json");
  const QString file = exportPanel(dir, path, QStringLiteral("forces"), format);
  QVERIFY(!file.isEmpty());
  const qint64 bytes = QFileInfo(file).size();
  qInfo("%s %s: %lld bytes", qPrintable(style), qPrintable(format), bytes);
  QVERIFY2(bytes <= 150 * 1024, qPrintable(QString::number(bytes)));
  QVERIFY(bytes > 1000);
  // Nothing of the figure is an embedded image.
  const QByteArray data = readAll(file);
  QCOMPARE(data.count("<image"), 0);
  QCOMPARE(data.count("/Subtype /Image"), 0);
}

void FigureStyleTest::vectorMarkersAreOnePathPerSeries() {
  QTemporaryDir dir;
  const QString marked =
      writeStyle(dir, QStringLiteral("marked.json"), R"({"markers": {"every": 8, "size_pt": 5}})");
  const QString plain = writeStyle(dir, QStringLiteral("plain.json"), R"({"markers": "none"})");
  QTemporaryDir marked_dir;
  QTemporaryDir plain_dir;
  const QString with_marks =
      exportPanel(marked_dir, marked, QStringLiteral("forces"), QStringLiteral("svg"), 15);
  const QString without =
      exportPanel(plain_dir, plain, QStringLiteral("forces"), QStringLiteral("svg"), 15);
  QVERIFY(!with_marks.isEmpty() && !without.isEmpty());
  const QByteArray a = readAll(with_marks);
  const QByteArray b = readAll(without);
  // The three fields' markers (circles, diamonds, triangles every 8th beam): three paths more,
  // each holding its 45 markers, and the legend's three samples show their marker: no image.
  QCOMPARE(a.count("<path") - b.count("<path"), 6);
  QCOMPARE(a.count("<image"), 0);
  QVERIFY2(a.size() > b.size() + 3 * 45 * 20, qPrintable(QString::number(a.size() - b.size())));
}

void FigureStyleTest::legendLabelsAreWholeAtPaperWidth() {
  QTemporaryDir dir;
  const QString gaussian = gaussianResolve(dir);
  QTemporaryDir out;
  const QString file = exportPanel(out, kStyles + QStringLiteral("paper.json"),
                                   QStringLiteral("forces"), QStringLiteral("svg"), 15, {gaussian});
  QVERIFY(!file.isEmpty());
  const QString svg = QString::fromUtf8(readAll(file));
  // 85 mm wide: the legend of two runs' fields wraps onto rows instead of cutting labels.
  const QRegularExpressionMatch size =
      QRegularExpression(QStringLiteral("width=\"([0-9.]+)mm\"")).match(svg);
  QVERIFY(size.hasMatch() && std::abs(size.captured(1).toDouble() - 85.0) < 0.5);
  const QStringList texts = svgTexts(svg);
  // Every field of every run, named by its run (colour = run, dash = field).
  for (const char* label :
       {"repulsive, laplace", "attractive, laplace", "total, laplace", "safe direction",
        "total, gaussian", "repulsive, gaussian", "attractive, gaussian"}) {
    QVERIFY2(texts.contains(QLatin1String(label)), qPrintable(texts.join(QLatin1Char('|'))));
  }
  for (const QString& text : texts) {
    QVERIFY2(!text.contains(QChar(0x2026)) && !text.contains(QLatin1String("...")),
             qPrintable(text));
  }
}

void FigureStyleTest::legendBesideThePlotNamesEverySeries_data() {
  QTest::addColumn<QString>("place");
  QTest::newRow("right (slides)") << QStringLiteral("right");
  QTest::newRow("left") << QStringLiteral("left");
}

void FigureStyleTest::legendBesideThePlotNamesEverySeries() {
  // Issue #28: beside the plot Qt's legend listed only the chart's own series, not the fields
  // and the scan drawn off the GUI thread.
  QFETCH(QString, place);
  QTemporaryDir dir;
  QString style = kStyles + QStringLiteral("slides.json");
  if (place != QLatin1String("right")) {
    QString json = QString::fromUtf8(readAll(style));
    json.replace(QLatin1String("\"legend\": \"right\""),
                 QStringLiteral("\"legend\": \"%1\"").arg(place));
    QVERIFY(json.contains(place));
    style = writeStyle(dir, QStringLiteral("beside.json"), json.toUtf8().constData());
  }
  const struct {
    const char* panel;
    QStringList labels;
  } figures[] = {
      {"forces", {"repulsive", "attractive", "total", "safe direction"}},
      {"scan", {"scan", "obstacles", "threshold 1.00 m", "obstacle beams"}},
  };
  for (const auto& figure : figures) {
    QTemporaryDir out;
    const QString file =
        exportPanel(out, style, QLatin1String(figure.panel), QStringLiteral("svg"), 15);
    QVERIFY(!file.isEmpty());
    const QStringList texts = svgTexts(QString::fromUtf8(readAll(file)));
    for (const QString& label : figure.labels) {
      QVERIFY2(texts.contains(label),
               qPrintable(label + QStringLiteral(": ") + texts.join(QLatin1Char('|'))));
    }
  }
}

void FigureStyleTest::outcomeMeasuresAsTheNavigator() {
  // The paper run measured from its recording is what the navigation loop measured running it.
  const apfm::Run run = apfm::bag::loadRun(kPaperRun.toStdString());
  const apfm::Parameters params = *run.meta->parameters;
  apfm::sim::Navigator nav(
      apfm::sim::roomFromJson(run.meta->room, apfm::JsonPath("recording", "meta.room")), params);
  nav.run();
  const apfm::plotter::RunOutcome outcome = apfm::plotter::runOutcome(run, params);
  QCOMPARE(outcome.status, std::string("reached"));
  QCOMPARE(outcome.steps, static_cast<int>(nav.frames().size()));
  QVERIFY(outcome.path_length_m && outcome.min_clearance_m);
  QVERIFY(!outcome.to_goal_m);  // the paper's room has a goal direction, no goal point
  QVERIFY2(std::abs(*outcome.path_length_m - nav.pathLengthM()) < 1e-9,
           qPrintable(QString::number(*outcome.path_length_m - nav.pathLengthM())));
  QVERIFY2(std::abs(*outcome.min_clearance_m - nav.minClearanceM()) < 1e-9,
           qPrintable(
               QStringLiteral("%1 vs %2").arg(*outcome.min_clearance_m).arg(nav.minClearanceM())));
  QVERIFY(*outcome.min_clearance_m > 0.0);
}

void FigureStyleTest::wallAheadEndIgnoresTheLastDirection() {
  // `apfm simulate` of a room without a goal point ends "reached_wall_ahead": a reached run too.
  QTemporaryDir dir;
  apfm::Run run = apfm::bag::loadRun(kPaperRun.toStdString());
  run.meta->status = "reached_wall_ahead";
  const QString path = QDir(dir.path()).filePath(QStringLiteral("wall_ahead.json"));
  apfm::bag::writeRecording(path.toStdString(), run);
  ExportOptions options;
  options.input = path;
  options.report_path = QDir(dir.path()).filePath(QStringLiteral("report.html"));
  QCOMPARE(runQuietly(options), 0);
  const QString page = QString::fromUtf8(readAll(options.report_path));
  QVERIFY(page.contains(QStringLiteral("The goal is reached; the safe direction")));
  QCOMPARE(page.count(QStringLiteral("is ignored")), 1);
}

void FigureStyleTest::comparisonReportTablesAndOverlaysTheRuns() {
  QTemporaryDir dir;
  const QString gaussian = gaussianResolve(dir);
  ExportOptions options;
  options.input = kPaperRun;
  options.compare = {gaussian};
  options.style_path = kStyles + QStringLiteral("paper.json");
  options.report_path = QDir(dir.path()).filePath(QStringLiteral("compare.html"));
  QCOMPARE(runQuietly(options), 0);
  const QString page = QString::fromUtf8(readAll(options.report_path));
  // The table of outcomes: its own number, the summary's columns, one row per run.
  QVERIFY(page.contains(QStringLiteral("<caption>Table 1. Outcomes of the runs compared")));
  for (const char* header : {"<th>run</th>", "<th>status</th>", "<th>steps</th>",
                             "<th>path (m)</th>", "<th>min clearance (m)</th>"}) {
    QVERIFY2(page.contains(QLatin1String(header)), header);
  }
  const apfm::Run run = apfm::bag::loadRun(kPaperRun.toStdString());
  const apfm::plotter::RunOutcome outcome = apfm::plotter::runOutcome(run, *run.meta->parameters);
  const QString clearance = QString::number(*outcome.min_clearance_m, 'f', 2);
  for (const char* name : {"laplace", "gaussian"}) {
    // A re-solve keeps the poses: both rows end as the run did, over the same path.
    const QString row =
        QStringLiteral(
            "<tr><td>%1</td><td>reached</td><td>28</td><td>%2</td>"
            "<td>%3</td>")
            .arg(QLatin1String(name), QString::number(*outcome.path_length_m, 'f', 2), clearance);
    QVERIFY2(page.contains(row), qPrintable(row + QStringLiteral(" in ") + page.left(3000)));
  }
  // One row of figures per chosen frame with the runs overlaid, numbered after the trajectory.
  QVERIFY(page.contains(QStringLiteral("Figure 1. Traversed path")));
  QVERIFY(page.contains(QStringLiteral("the paths of the runs compared with it (gaussian)")));
  for (const char* own :
       {"Figure 2. Frame 0 / 27", "Figure 3. Frame 15 / 27", "Figure 4. Frame 27 / 27"}) {
    const qsizetype at = page.indexOf(QLatin1String(own));
    QVERIFY2(at >= 0, own);
    QVERIFY(page.indexOf(QStringLiteral("the runs compared overlaid"), at) > at);
  }
  QVERIFY(!page.contains(QStringLiteral("Figure 5")));
  QVERIFY(!page.contains(QRegularExpression(QStringLiteral("Fig\\. ?\\d"))));
  // Each run's safe direction in the caption, the last frame's ignored for both (both reached).
  QVERIFY(page.contains(QRegularExpression(QStringLiteral("laplace −?[0-9]+\\.[0-9]°; gaussian"))));
  QCOMPARE(page.count(QStringLiteral("(ignored: the goal is reached)")), 2);
  // The PDF form: one page layout, the overlaid figures as vector paths.
  options.report_path = QDir(dir.path()).filePath(QStringLiteral("compare.pdf"));
  QCOMPARE(runQuietly(options), 0);
  const QByteArray pdf = readAll(options.report_path);
  QVERIFY(pageCount(pdf) >= 2);
  QCOMPARE(pdf.count("/Subtype /Image"), 0);
}

void FigureStyleTest::reportHasOnePageLayout() {
  QTemporaryDir dir;
  ExportOptions options;
  options.input = kPaperRun;
  options.report_path = QDir(dir.path()).filePath(QStringLiteral("report.pdf"));
  options.frames = QStringLiteral("0,5,10,15,20,27");
  options.style_path = kStyles + QStringLiteral("paper.json");
  QString out;
  QString err;
  QTextStream out_stream(&out);
  QTextStream err_stream(&err);
  QCOMPARE(runExport(options, out_stream, err_stream), 0);
  const QByteArray pdf = readAll(options.report_path);
  QVERIFY(pageCount(pdf) >= 2);
  const QRegularExpression box(QStringLiteral("/MediaBox \\[([^\\]]+)\\]"));
  QSet<QString> boxes;
  for (auto it = box.globalMatch(QString::fromLatin1(pdf)); it.hasNext();) {
    boxes << it.next().captured(1).simplified();
  }
  QCOMPARE(boxes.size(), 1);  // every page A4 portrait
  const QStringList sides = boxes.values().front().split(QLatin1Char(' '));
  QVERIFY(sides.value(3).toDouble() > sides.value(2).toDouble());
}

void FigureStyleTest::captionsAreTheReportsOwn() {
  QTemporaryDir dir;
  ExportOptions options;
  options.input = kPaperRun;
  options.report_path = QDir(dir.path()).filePath(QStringLiteral("report.html"));
  options.style_path = kStyles + QStringLiteral("paper.json");
  QString out;
  QString err;
  QTextStream out_stream(&out);
  QTextStream err_stream(&err);
  QCOMPARE(runExport(options, out_stream, err_stream), 0);
  const QString page = QString::fromUtf8(readAll(options.report_path));
  for (const char* own : {"Figure 1. Traversed path", "Figure 2. Frame 0 / 27",
                          "Figure 3. Frame 15 / 27", "Figure 4. Frame 27 / 27"}) {
    QVERIFY2(page.contains(QLatin1String(own)), own);
  }
  QVERIFY(!page.contains(QRegularExpression(QStringLiteral("Fig\\. ?\\d"))));
  QVERIFY(!page.contains(QStringLiteral("Figure 5")));
  // The paper run reached its goal: the last frame's safe direction is not taken.
  const qsizetype last = page.indexOf(QStringLiteral("Figure 4."));
  QVERIFY(page.indexOf(QStringLiteral("The goal is reached; the safe direction"), last) > last);
  QCOMPARE(page.count(QStringLiteral("is ignored")), 1);
  // The words follow the style: the paper style draws the repulsive field dashed, no markers.
  QVERIFY(page.contains(QStringLiteral("Repulsive (dashed line)")));
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::FigureStyleTest)
#include "figure_style_test.moc"
