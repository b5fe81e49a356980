// The figure check (figure_check.h) over what the plotter draws of the data users have: a
// recording in its room, a TurtleBot3-like bag whose robot starts metres from the origin with its
// first scan before its first odometry and many no-return beams, a comparison of two runs with
// the same end, a bag's what-if, a live run stepped a few frames; each panel as the exporter draws
// it, in the screen, paper and
// slides styles, at the style's figure size.
#include "figure_check.h"

#include <QChartView>
#include <QDir>
#include <QDoubleSpinBox>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QGraphicsView>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>
#include <cmath>

#include "apfm/bag/run_reader.h"
#include "apfm/eval/results_csv.h"
#include "apfm/run_resolver.h"
#include "bag_context.h"
#include "cdr_builder.h"
#include "export/export_options.h"
#include "export/plot_renderer.h"
#include "export/report_writer.h"
#include "figure_style.h"
#include "live/live_session.h"
#include "panels/forces_panel.h"
#include "panels/frame_details_panel.h"
#include "panels/parameters_panel.h"
#include "panels/room_panel.h"
#include "panels/room_view.h"
#include "panels/scan_panel.h"
#include "panels/series_panel.h"
#include "results/results_charts.h"
#include "results/results_window.h"
#include "run_model.h"
#include "sqlite_bag_fixture.h"
#include "test_support.h"

namespace apfm::plotter {
namespace {

namespace bagtest = apfm::bag::test;

constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;
constexpr int kScans = 25;
constexpr int kBeams = 360;
// Where the bag's robot starts (metres): far from the origin, as a Gazebo world's spawn point.
constexpr double kStartX = 2.19;
constexpr double kStartY = 1.10;

/// A 3.5 m LaserScan at 5 Hz of a robot in a 3 x 2 m box around its start (walls beyond the
/// range are no return), every fourth beam dropped as well.
std::vector<std::byte> boxScan(int k, double x) {
  bagtest::CdrBuilder b(false, false);
  const float inc = static_cast<float>(2.0 * M_PI / kBeams);
  const float angle_min = static_cast<float>(-M_PI) + inc;
  b.header(1'700'000'000 + k / 5, static_cast<std::uint32_t>((k % 5) * 200'000'000), "base_scan");
  b.f32(angle_min).f32(angle_min + inc * (kBeams - 1)).f32(inc);
  b.f32(0).f32(0.2f).f32(0.12f).f32(3.5f);
  b.u32(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const double a = angle_min + inc * i;
    // Walls at x = start +- 1.5, y = start +- 1 (the robot heads along +x).
    const double dx =
        std::cos(a) > 0 ? (kStartX + 1.5 - x) / std::cos(a) : (kStartX - 1.5 - x) / std::cos(a);
    const double dy = std::sin(a) > 0 ? 1.0 / std::sin(a) : -1.0 / std::sin(a);
    double r = std::min(std::abs(dx), std::abs(dy));
    if (i % 4 == 0 || r > 3.5) r = INFINITY;
    b.f32(static_cast<float>(r));
  }
  b.u32(0);
  return b.bytes();
}

std::vector<bagtest::FixtureMessage> farBagMessages() {
  std::vector<bagtest::FixtureMessage> m;
  for (int k = 0; k < kScans; ++k) {
    const double t = 0.2 * k;
    m.push_back({1, kT0 + std::int64_t{k} * 200'000'000, boxScan(k, kStartX + 0.08 * t)});
  }
  // Odometry at 20 Hz from 40 ms after the first scan.
  for (int j = 0; j < 4 * kScans; ++j) {
    const std::int64_t at = 40'000'000 + std::int64_t{j} * 50'000'000;
    m.push_back({2, kT0 + at,
                 bagtest::odometryCdr(false, false,
                                      static_cast<std::int32_t>(1'700'000'000 + at / 1'000'000'000),
                                      static_cast<std::uint32_t>(at % 1'000'000'000),
                                      kStartX + 0.08 * (at * 1e-9), kStartY, 0.0)});
  }
  return m;
}

const std::vector<bagtest::FixtureTopic> kTopics = {{1, "/scan", "sensor_msgs/msg/LaserScan"},
                                                    {2, "/odom", "nav_msgs/msg/Odometry"}};

FigureStyle styleNamed(const QString& name) {
  return name == QLatin1String("screen")
             ? FigureStyle::screen()
             : FigureStyle::readFile(QStringLiteral(APFM_SAMPLES_DIR "/styles/%1.json").arg(name));
}

/// A BARN results table as `apfm evaluate --benchmark barn` writes it: 5 methods on 12 worlds,
/// each with a status, a time and a score, and path efficiencies over an odd range (0.696 to
/// 0.98, the box plots' ticks once fell at 0.696 / 0.776 / 1.014).
std::vector<apfm::eval::RunMetrics> barnResults() {
  std::vector<apfm::eval::RunMetrics> rows;
  const char* methods[] = {"laplace", "gaussian", "sech", "logistic", "apf"};
  for (int w = 0; w < 12; ++w) {
    for (int m = 0; m < 5; ++m) {
      apfm::eval::RunMetrics r;
      r.room = "world_" + std::to_string(25 * w);
      r.method = methods[m];
      const int k = (7 * w + 3 * m) % 10;
      r.status = k < 6 ? "reached" : k < 8 ? "collision" : "timeout";
      r.steps = 20 + k;
      r.path_length_m = 10.0 + 0.3 * k;
      r.path_efficiency = 0.696 + 0.0284 * ((w + m) % 11);
      r.min_clearance_m = 0.05 + 0.013 * ((3 * w + m) % 9);
      r.mean_clearance_m = 0.8 + 0.01 * k;
      r.heading_oscillation_deg = 5.0 + k;
      r.mean_compute_us = 2.0;
      r.max_compute_us = 20.0;
      r.time_s = r.status == "timeout" ? 100.0 : 9.0 + k;
      r.score = r.status == "reached" ? 0.5 - 0.03 * k - 0.01 * m : 0.0;
      rows.push_back(r);
    }
  }
  return rows;
}

apfm::Run gaussianOf(const apfm::Run& run) {
  apfm::Parameters params;
  if (run.meta && run.meta->parameters) params = *run.meta->parameters;
  params.kernel = "gaussian";
  return apfm::resolveRun(run, params, "test");
}

}  // namespace

class FigureCheckTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void figuresRead_data();
  void figuresRead();
  void reportPagesRead_data();
  void reportPagesRead();
  void bagRoomHoldsRobotPathAndReturns();
  void returnsMapShowsWhatTheRobotSaw();
  void checkFindsWhatAReaderWouldSee();
  void parametersShowEveryAllowedValue();
  void pngAtPrintResolution();
  void seriesAxisIsTimeForRunsWithTimes();
  void identicalScanOfASecondRunShows();
  void whatIfDrawsEveryField();
  void scanFanLeavesNoReturnBeamsOut();
  void bagDetailsSayWhenAndWhere();
  void resultsRead_data();
  void resultsRead();

 private:
  /// The model of case `name` (see figuresRead_data).
  void loadCase(RunModel& model, const QString& name);

  QTemporaryDir dir_;
  QString bag_;
  QString results_;
};

void FigureCheckTest::initTestCase() {
  // The live run's journal goes to the test's own data folder.
  QStandardPaths::setTestModeEnabled(true);
  QVERIFY(dir_.isValid());
  bag_ = dir_.filePath(QStringLiteral("far_start.db3"));
  bagtest::writeSqliteBag(bag_.toStdString(), 4, kTopics, farBagMessages());
  QVERIFY(QFileInfo(bag_).size() < 300'000);
  results_ = dir_.filePath(QStringLiteral("barn.csv"));
  apfm::eval::writeResultsCsv(results_.toStdString(), barnResults());
}

void FigureCheckTest::loadCase(RunModel& model, const QString& name) {
  const QString paper_room = QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json");
  if (name == QLatin1String("room recording")) {
    model.setRun(apfm::bag::loadRun(paper_room.toStdString()), paper_room);
  } else if (name == QLatin1String("bag far from the origin")) {
    model.setRun(apfm::bag::loadRun(bag_.toStdString()), bag_);
  } else if (name == QLatin1String("comparison, same end")) {
    apfm::Run run = apfm::bag::loadRun(paper_room.toStdString());
    apfm::Run other = gaussianOf(run);
    model.setRun(std::move(run), paper_room);
    model.addComparison(std::move(other), QStringLiteral("gaussian"));
  } else {  // a bag's what-if
    apfm::Run run = apfm::bag::loadRun(bag_.toStdString());
    apfm::Run other = gaussianOf(run);
    model.setRun(std::move(run), bag_);
    model.setWhatIf(std::move(other), QStringLiteral("what-if"));
  }
}

void FigureCheckTest::figuresRead_data() {
  QTest::addColumn<QString>("data");
  QTest::addColumn<QString>("style");
  for (const char* data : {"room recording", "bag far from the origin", "comparison, same end",
                           "a bag's what-if", "live run"}) {
    for (const char* style : {"screen", "paper", "slides"}) {
      QTest::newRow(qPrintable(QStringLiteral("%1, %2").arg(data, style))) << data << style;
    }
  }
}

void FigureCheckTest::figuresRead() {
  QFETCH(QString, data);
  QFETCH(QString, style);
  RunModel model;
  // A live simulation of the paper's room, stepped a few frames as a user would.
  LiveSession live(&model);
  if (data == QLatin1String("live run")) {
    live.open(QStringLiteral(APFM_SAMPLES_DIR "/rooms/paper_room.json"), apfm::Parameters{});
    for (int step = 0; step < 6; ++step) QVERIFY(live.step());
  } else {
    loadCase(model, data);
  }
  QVERIFY(model.frameCount() > 2);
  PlotRenderer renderer(&model);
  const FigureStyle figure_style = styleNamed(style);
  renderer.setFigureStyle(figure_style);
  const QSize size = figure_style.figureSizePx(renderer.resolution(), QSize(800, 500));
  QStringList problems;
  for (int frame : {0, 1, model.frameCount() / 2, model.frameCount() - 1}) {
    model.setCurrentIndex(frame);
    for (const QString& name : PlotRenderer::panelNames()) {
      renderer.image(name, size);
      Panel* panel = renderer.panel(name);
      const QStringList found =
          name == QLatin1String("room")
              ? figure_check::checkRoom(*static_cast<RoomPanel*>(panel), figure_style.font_family)
              : figure_check::checkChartPanel(*panel, figure_style.font_family);
      for (const QString& p : found) {
        problems << QStringLiteral("%1, frame %2: %3").arg(name).arg(frame).arg(p);
      }
    }
  }
  problems.removeDuplicates();
  QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
}

void FigureCheckTest::reportPagesRead_data() {
  QTest::addColumn<QString>("data");
  QTest::addColumn<QString>("style");
  for (const char* data : {"room recording", "bag far from the origin", "comparison, same end"}) {
    for (const char* style : {"screen", "paper", "slides"}) {
      QTest::newRow(qPrintable(QStringLiteral("%1, %2").arg(data, style))) << data << style;
    }
  }
}

void FigureCheckTest::reportPagesRead() {
  QFETCH(QString, data);
  QFETCH(QString, style);
  RunModel model;
  loadCase(model, data);
  const FigureStyle figure_style = styleNamed(style);
  PlotRenderer renderer(&model);
  renderer.setFigureStyle(figure_style);
  ReportWriter report(&model, &renderer, figure_style);
  const std::vector<int> frames{0, model.frameCount() / 2, model.frameCount() - 1};
  report.writePdf(dir_.filePath(QStringLiteral("report.pdf")), frames);
  const QList<ReportWriter::Block>& blocks = report.blocks();
  const QRectF page = report.printableArea();
  QVERIFY(!blocks.isEmpty() && !page.isEmpty());
  QStringList problems;
  const auto name = [](const ReportWriter::Block& b) {
    return QStringLiteral("page %1 '%2' (%3, %4, %5 x %6)")
        .arg(b.page + 1)
        .arg(b.what.left(40))
        .arg(b.rect.x(), 0, 'f', 0)
        .arg(b.rect.y(), 0, 'f', 0)
        .arg(b.rect.width(), 0, 'f', 0)
        .arg(b.rect.height(), 0, 'f', 0);
  };
  // Every text and figure inside the page's printable area, none over another.
  for (qsizetype i = 0; i < blocks.size(); ++i) {
    if (!page.adjusted(-1, -1, 1, 1).contains(blocks[i].rect)) {
      problems << name(blocks[i]) + QStringLiteral(" leaves the printable area");
    }
    for (qsizetype j = i + 1; j < blocks.size(); ++j) {
      const QRectF both = blocks[i].rect.intersected(blocks[j].rect);
      if (blocks[i].page == blocks[j].page && both.width() > 1.0 && both.height() > 1.0) {
        problems << name(blocks[i]) + QStringLiteral(" overlaps ") + name(blocks[j]);
      }
    }
  }
  // Each figure read as the page draws it: its panel at its size on the page, at its frame
  // (the trajectory at the last one, each row's at its frame).
  std::size_t row = 0;
  for (const ReportWriter::Block& b : blocks) {
    if (b.what != QLatin1String("room") && b.what != QLatin1String("scan") &&
        b.what != QLatin1String("forces")) {
      continue;
    }
    const bool room = b.what == QLatin1String("room");
    model.setCurrentIndex(room ? model.frameCount() - 1 : frames[std::min(row, frames.size() - 1)]);
    renderer.image(b.what, b.rect.size().toSize());
    Panel* panel = renderer.panel(b.what);
    const QStringList found =
        room ? figure_check::checkRoom(*static_cast<RoomPanel*>(panel), figure_style.font_family)
             : figure_check::checkChartPanel(*panel, figure_style.font_family);
    for (const QString& p : found) problems << name(b) + QStringLiteral(": ") + p;
    if (b.what == QLatin1String("forces")) ++row;
  }
  problems.removeDuplicates();
  QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
}

void FigureCheckTest::bagRoomHoldsRobotPathAndReturns() {
  RunModel model;
  RoomPanel room(&model);
  room.setTheme(Theme::light());
  room.resize(600, 450);
  room.renderImage(QSize(600, 450));
  model.setRun(apfm::bag::loadRun(bag_.toStdString()), bag_);
  room.renderImage(QSize(600, 450));
  // Frame 0 comes 40 ms before the first odometry: no robot at the origin, and the hint says why.
  QCOMPARE(model.currentIndex(), 0);
  QVERIFY(room.robotRect().isNull());
  QVERIFY2(room.hintText().contains(QLatin1String("pose yet")), qPrintable(room.hintText()));
  QVERIFY(room.returnsRect().isNull());
  model.setCurrentIndex(1);
  QVERIFY(!room.robotRect().isNull());
  QVERIFY(room.robotRect().contains(QPointF(kStartX + 0.08 * 0.2, kStartY)));
  QVERIFY(!room.hintText().contains(QLatin1String("pose yet")));
  // The returns are in the world frame, around the start (the box's walls), and in view.
  const QRectF returns = room.returnsRect();
  QVERIFY(!returns.isNull());
  QVERIFY2(returns.left() > kStartX - 1.6 && returns.right() < kStartX + 1.6,
           qPrintable(QStringLiteral("%1 .. %2").arg(returns.left()).arg(returns.right())));
  QStringList problems = figure_check::checkRoom(room, FigureStyle::screen().font_family);
  QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
  // Zoomed in (not panned), the view follows the robot to the last frame.
  room.view()->zoomBy(4.0);
  model.setCurrentIndex(model.frameCount() - 1);
  QVERIFY(room.view()->shownWorld().contains(room.robotRect().center()));
  // Fit shows everything again.
  room.view()->fit();
  problems = figure_check::checkRoom(room, FigureStyle::screen().font_family);
  QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
  QVERIFY(room.view()->shownWorld().contains(returns));
}

void FigureCheckTest::returnsMapShowsWhatTheRobotSaw() {
  RunModel model;
  RoomPanel room(&model);
  model.setRun(apfm::bag::loadRun(bag_.toStdString()), bag_);
  QVERIFY(!room.returnsMapShown());
  QCOMPARE(room.returnsMapCells(), 0);
  model.setCurrentIndex(1);
  room.setReturnsMapShown(true);
  const int early = room.returnsMapCells();
  QVERIFY(early > 0);
  model.setCurrentIndex(model.frameCount() - 1);
  // The robot drove on: more of the box's walls seen.
  QVERIFY2(room.returnsMapCells() > early,
           qPrintable(QStringLiteral("%1 -> %2").arg(early).arg(room.returnsMapCells())));
  room.setReturnsMapShown(false);
  QCOMPARE(room.returnsMapCells(), 0);
}

void FigureCheckTest::checkFindsWhatAReaderWouldSee() {
  // The check can fail: overlapping, elided and foreign-font texts, texts out of the figure, and
  // an axis of two odd ticks are each reported.
  QGraphicsScene scene(0, 0, 400, 300);
  QGraphicsView view(&scene);
  view.setFrameShape(QFrame::NoFrame);
  view.setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view.setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view.resize(400, 300);
  view.setSceneRect(0, 0, 400, 300);
  view.show();
  QVERIFY(QTest::qWaitForWindowExposed(&view));
  const QFont sans(QStringLiteral("DejaVu Sans"));
  scene.addSimpleText(QStringLiteral("reached (wall ahead)"), sans)->setPos(100, 100);
  scene.addSimpleText(QStringLiteral("gaussian: reached"), sans)->setPos(110, 104);
  scene.addText(QStringLiteral("0.5…"), sans)->setPos(10, 10);
  scene.addSimpleText(QStringLiteral("cut"), sans)->setPos(390, 290);
  scene.addSimpleText(QStringLiteral("serif"), QFont(QStringLiteral("DejaVu Serif")))
      ->setPos(10, 200);
  const QStringList problems = figure_check::checkTexts(
      figure_check::viewTexts(view), QRectF(view.viewport()->rect()), sans.family());
  const QString all = problems.join(QLatin1Char('\n'));
  QVERIFY2(all.contains(QLatin1String("overlaps")), qPrintable(all));
  QVERIFY2(all.contains(QLatin1String("elided")), qPrintable(all));
  QVERIFY2(all.contains(QLatin1String("'cut'")) && all.contains(QLatin1String("outside")),
           qPrintable(all));
  QVERIFY2(all.contains(QLatin1String("not the style's")), qPrintable(all));

  QValueAxis axis;
  axis.setRange(0.696, 1.014);
  axis.setTickCount(2);
  const QStringList ticks = figure_check::checkValueAxis(axis, QStringLiteral("test"));
  QCOMPARE(ticks.size(), 2);  // two ticks, and not at a round step
  QValueAxis round;
  round.setRange(0.0, 2.0);
  round.setTickType(QValueAxis::TicksDynamic);
  round.setTickAnchor(0.0);
  round.setTickInterval(0.5);
  QVERIFY(figure_check::checkValueAxis(round, QStringLiteral("test")).isEmpty());
}

void FigureCheckTest::parametersShowEveryAllowedValue() {
  // A BARN run: 30 m of range at 2 m/s, past the sliders' ends (12 m, 1 m/s).
  ParametersPanel panel;
  apfm::Parameters params;
  params.range_max = 30.0;
  params.speed = 2.0;
  panel.setParameters(params);
  QCOMPARE(panel.spinBox(QStringLiteral("range_max"))->value(), 30.0);
  QCOMPARE(panel.spinBox(QStringLiteral("speed"))->value(), 2.0);
  panel.spinBox(QStringLiteral("range_max"))->setValue(40.0);
  QCOMPARE(panel.parameters().range_max, 40.0);
}

void FigureCheckTest::pngAtPrintResolution() {
  RunModel model;
  loadCase(model, QStringLiteral("room recording"));
  PlotRenderer renderer(&model);
  const QSize size(321, 234);
  const QImage screen = renderer.image(QStringLiteral("forces"), size);
  const QImage print = renderer.image(QStringLiteral("forces"), size, 600.0);
  const double scale = 600.0 / renderer.resolution();
  QCOMPARE(print.width(), static_cast<int>(std::lround(size.width() * scale)));
  QCOMPARE(print.dotsPerMeterX(), static_cast<int>(std::lround(600.0 / 0.0254)));
  QVERIFY(print.width() > 2 * screen.width());
  QVERIFY(hasColour(print, Theme::light().total));
  QCOMPARE(pngDpi(0.0, QStringLiteral("paper")), 600.0);
  QCOMPARE(pngDpi(0.0, QStringLiteral("screen")), 0.0);
  QCOMPARE(pngDpi(300.0, QStringLiteral("paper")), 300.0);
}

void FigureCheckTest::seriesAxisIsTimeForRunsWithTimes() {
  RunModel model;
  SeriesPanel series(&model);
  model.setRun(apfm::bag::loadRun(bag_.toStdString()), bag_);
  const auto x_axis = [&](int metric) {
    return qobject_cast<QValueAxis*>(
        series.metricView(metric)->chart()->axes(Qt::Horizontal).value(0));
  };
  // A bag's scans at 5 Hz: the x axis is time, 0 to 4.8 s, and each point at its frame's time.
  QVERIFY(series.xInSeconds());
  QCOMPARE(x_axis(SeriesPanel::SafeAngle)->titleText(), QStringLiteral("time (s)"));
  QCOMPARE(x_axis(SeriesPanel::SafeAngle)->min(), 0.0);
  QVERIFY(std::abs(x_axis(SeriesPanel::SafeAngle)->max() - 0.2 * (kScans - 1)) < 1e-6);
  const QLineSeries* safe = series.runSeries(SeriesPanel::SafeAngle, 0);
  QCOMPARE(safe->count(), kScans);
  for (int i = 0; i < kScans; ++i) {
    QVERIFY(std::abs(safe->at(i).x() - *model.run().frames[static_cast<std::size_t>(i)].time_s) <
            1e-9);
  }
  // The cursor follows in seconds, and a click at a time moves to the frame nearest it.
  model.setCurrentIndex(7);
  QVERIFY(std::abs(series.cursorSeries(SeriesPanel::SafeAngle)->at(0).x() - 1.4) < 1e-6);
  QCOMPARE(series.frameAt(1.45), 7);
  QCOMPARE(series.frameAt(1.55), 8);
  QCOMPARE(series.frameAt(-3.0), 0);
  QCOMPARE(series.frameAt(99.0), kScans - 1);
  // Every chart shown names its quantity with its unit.
  for (int m = 0; m < SeriesPanel::kMetrics; ++m) {
    if (!series.metricView(m)->isVisibleTo(&series)) continue;
    const QString title = series.metricView(m)->chart()->title();
    QVERIFY2(title.contains(QLatin1Char('(')) && title.endsWith(QLatin1Char(')')),
             qPrintable(title));
  }
  // Compared with a run without times: frames for both.
  apfm::Run timeless = model.run();
  for (apfm::Frame& f : timeless.frames) f.time_s.reset();
  model.addComparison(std::move(timeless), QStringLiteral("timeless"));
  QVERIFY(!series.xInSeconds());
  QCOMPARE(x_axis(SeriesPanel::SafeAngle)->titleText(), QStringLiteral("frame"));
  QCOMPARE(x_axis(SeriesPanel::SafeAngle)->max(), kScans - 1.0);
  QCOMPARE(series.cursorSeries(SeriesPanel::SafeAngle)->at(0).x(), 7.0);
  QCOMPARE(series.frameAt(8.2), 8);
  // A file of the paper's node has no times: frames.
  const QString node = QStringLiteral(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json");
  model.setRun(apfm::bag::loadRun(node.toStdString()), node);
  QVERIFY(!series.xInSeconds());
  QCOMPARE(x_axis(SeriesPanel::SafeAngle)->titleText(), QStringLiteral("frame"));
}

void FigureCheckTest::identicalScanOfASecondRunShows() {
  RunModel model;
  ScanPanel scan(&model);
  RoomPanel room(&model);
  apfm::Run run = apfm::bag::loadRun(bag_.toStdString());
  // The same scans less the last: matched by time, the scan shown is the same as the main one's.
  apfm::Run same = run;
  same.frames.pop_back();
  model.setRun(std::move(run), bag_);
  QCOMPARE(room.endText(), QString());  // a bag alone has no status: no end label
  model.addComparison(std::move(same), QStringLiteral("B"));
  QVERIFY(!model.comparisons().front().by_index);
  // In a comparison every run's end is named, the main run's too (it has no status).
  QCOMPARE(room.endText(), model.runName(0));
  QVERIFY(!room.endText().isEmpty());
  model.setCurrentIndex(5);
  QLineSeries* other = scan.comparedScanSeries(0);
  QVERIFY(other);
  QVERIFY2(other->name().contains(QLatin1String("B: same scan as")), qPrintable(other->name()));
  // Drawn dashed over the main run's line: both colours show.
  QCOMPARE(other->pen().style(), Qt::DashLine);
  // Past the other run's end its last scan is matched; change one reading: no longer the same.
  apfm::Run changed = model.run();
  changed.frames.pop_back();
  for (apfm::Frame& f : changed.frames) {
    if (!f.scan) continue;
    f.scan->ranges_m[10] = 0.5;
  }
  model.removeComparison(0);
  model.addComparison(std::move(changed), QStringLiteral("C"));
  model.setCurrentIndex(6);
  other = scan.comparedScanSeries(0);
  QVERIFY(other);
  QCOMPARE(other->name(), QStringLiteral("scan, C"));
  QCOMPARE(other->pen().style(), Qt::SolidLine);
}

void FigureCheckTest::whatIfDrawsEveryField() {
  RunModel model;
  ForcesPanel forces(&model);
  loadCase(model, QStringLiteral("a bag's what-if"));
  model.setCurrentIndex(3);
  // Every field of the what-if is drawn, in its colour, the dash telling the field.
  QList<Qt::PenStyle> dashes;
  for (int which = 0; which < 3; ++which) {
    QLineSeries* field = forces.comparedFieldSeries(0, which);
    QVERIFY(field);
    QVERIFY2(field->count() > 0, qPrintable(field->name()));
    QVERIFY(field->isVisible());
    QCOMPARE(field->pen().color(), model.runColour(1));
    dashes << field->pen().style();
  }
  QVERIFY(forces.comparedFieldSeries(0, 1)->name().startsWith(QLatin1String("attractive, ")));
  QVERIFY(dashes[0] != dashes[1] && dashes[1] != dashes[2] && dashes[0] != dashes[2]);
  // The base run's fields likewise: its colour, the same dash per field.
  QLineSeries* base[] = {forces.repulsiveSeries(), forces.attractiveSeries(), forces.totalSeries()};
  for (int which = 0; which < 3; ++which) {
    QCOMPARE(base[which]->pen().color(), model.runColour(0));
    QCOMPARE(base[which]->pen().style(), dashes[which]);
  }
  // Hiding a field hides it for every run.
  forces.setSeriesVisible(1, false);
  QVERIFY(!forces.comparedFieldSeries(0, 1)->isVisible());
}

void FigureCheckTest::scanFanLeavesNoReturnBeamsOut() {
  RunModel model;
  RoomPanel room(&model);
  model.setRun(apfm::bag::loadRun(bag_.toStdString()), bag_);
  model.setCurrentIndex(1);
  const QRectF robot = room.robotRect();
  QVERIFY(!robot.isNull());
  const QPointF origin = robot.center();
  const QPainterPath fan = room.scanFan();
  QVERIFY(fan.elementCount() > kBeams / 2);
  // The box's walls are at most 1.81 m away: nothing of the fan reaches the 3.5 m range.
  for (int i = 0; i < fan.elementCount(); ++i) {
    const QPointF p = fan.elementAt(i);
    QVERIFY2(std::hypot(p.x() - origin.x(), p.y() - origin.y()) < 1.9,
             qPrintable(QStringLiteral("%1, %2").arg(p.x()).arg(p.y())));
  }
  // A beam with no return (every fourth) is a gap; between two returns the fan is filled.
  const apfm::Scan& scan = *model.run().frames[1].scan;
  const double yaw = model.run().frames[1].pose_world->yaw_rad;
  const auto along = [&](double angle, double r) {
    return origin + QPointF(std::cos(yaw + angle), std::sin(yaw + angle)) * r;
  };
  QVERIFY(!std::isfinite(scan.ranges_m[100]));
  QVERIFY(!fan.contains(along(scan.angleRad(100), 0.3)));
  QVERIFY(std::isfinite(scan.ranges_m[101]) && std::isfinite(scan.ranges_m[102]));
  QVERIFY(fan.contains(along(0.5 * (scan.angleRad(101) + scan.angleRad(102)), 0.3)));
}

void FigureCheckTest::bagDetailsSayWhenAndWhere() {
  RunModel model;
  FrameDetailsPanel details(&model);
  model.setRun(apfm::bag::loadRun(bag_.toStdString()), bag_);
  // The first scan's stamp, 1,700,000,000 s after the epoch, as a date and time in UTC.
  QCOMPARE(details.clockLabel()->text(), QStringLiteral("2023-11-14T22:13:20.000Z (UTC)"));
  QVERIFY(details.clockLabel()->isVisibleTo(&details));
  const QString topics = details.topicsLabel()->text();
  QVERIFY(details.topicsLabel()->isVisibleTo(&details));
  for (const char* part : {"/scan (sensor_msgs/msg/LaserScan)", "frame base_scan",
                           "odometry /odom (nav_msgs/msg/Odometry)"}) {
    QVERIFY2(topics.contains(QLatin1String(part)), qPrintable(topics));
  }
  QCOMPARE(isoUtc(1'700'000'000'123'456'789), QStringLiteral("2023-11-14T22:13:20.123Z"));
  // A recording of a simulation has no clock and is no bag: neither row.
  const QString paper_room = QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json");
  model.setRun(apfm::bag::loadRun(paper_room.toStdString()), paper_room);
  QVERIFY(!details.clockLabel()->isVisibleTo(&details));
  QVERIFY(!details.topicsLabel()->isVisibleTo(&details));
}

void FigureCheckTest::resultsRead_data() {
  QTest::addColumn<QString>("style");
  for (const char* style : {"screen", "paper", "slides"}) QTest::newRow(style) << style;
}

// BARN's results (issue 28): the window at its default size and `--export charts` at the style's
// figure size, every chart (the score chart with its intervals first) read by the figure check;
// legends that name the methods; a summary table that needs no scrolling.
void FigureCheckTest::resultsRead() {
  QFETCH(QString, style);
  const FigureStyle figure_style = styleNamed(style);
  ResultsWindow window(results_);
  window.setFigureStyle(figure_style);
  QCOMPARE(window.chartNames(),
           QStringList({"score", "outcomes", "path_efficiency", "min_clearance"}));
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  const QStringList methods = {"laplace", "gaussian", "sech", "logistic", "apf"};
  QStringList problems;
  auto check = [&](QChartView& view, const QString& where) {
    for (const QString& p : figure_check::checkChartView(view, figure_style.font_family)) {
      problems << QStringLiteral("%1: %2").arg(where, p);
    }
    QChart* chart = view.chart();
    if (!chart->legend()->isVisible()) return;
    QStringList named;
    for (QLegendMarker* marker : chart->legend()->markers()) {
      if (marker->isVisible()) named << marker->label();
    }
    if (named != methods) {
      problems << QStringLiteral("%1: the legend names %2").arg(where, named.join(", "));
    }
  };
  auto* tabs = window.findChild<QTabWidget*>(QStringLiteral("resultsCharts"));
  QVERIFY(tabs);
  for (const QString& name : window.chartNames()) {
    QChartView* view = window.chartView(name);
    QVERIFY(view);
    tabs->setCurrentWidget(view);
    QCoreApplication::processEvents();
    check(*view, QStringLiteral("window %1").arg(name));
  }
  // The score chart: a bar per method with an interval over it (one series each).
  QChart* score = window.chartView(QStringLiteral("score"))->chart();
  QCOMPARE(score->series().size(), 1 + methods.size());
  QTableWidget* table = window.summaryTable();
  QCOMPARE(table->rowCount(), 5);
  QVERIFY2(table->horizontalScrollBar()->maximum() == 0,
           qPrintable(QStringLiteral("the summary scrolls by %1 px at %2 px")
                          .arg(table->horizontalScrollBar()->maximum())
                          .arg(table->viewport()->width())));
  QCOMPARE(table->verticalScrollBar()->maximum(), 0);
  // The exported charts, laid out at the style's figure size as --export charts does.
  const QSize size = figure_style.figureSizePx(96.0, QSize(900, 560));
  for (const QString& name : window.chartNames()) {
    QChartView view(makeResultsChart(name, window.rows(), figure_style));
    view.resize(size);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    check(view,
          QStringLiteral("export %1 at %2x%3").arg(name).arg(size.width()).arg(size.height()));
  }
  problems.removeDuplicates();
  QVERIFY2(problems.isEmpty(), qPrintable(problems.join(QLatin1Char('\n'))));
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::FigureCheckTest)
#include "figure_check_test.moc"
