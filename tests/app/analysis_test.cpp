#include <QAction>
#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QDockWidget>
#include <QFile>
#include <QGraphicsSimpleTextItem>
#include <QLabel>
#include <QLineSeries>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "apfm/forces_file.h"
#include "apfm/robot_model.h"
#include "apfm/run_resolver.h"
#include "apfm/sim/box.h"
#include "apfm/sim/room.h"
#include "apfm/sim/room_file.h"
#include "export/export_command.h"
#include "export/export_options.h"
#include "fixed_text.h"
#include "frame_matching.h"
#include "frame_series.h"
#include "live/live_controller.h"
#include "live/live_session.h"
#include "main_window.h"
#include "panels/chart_interaction.h"
#include "panels/forces_panel.h"
#include "panels/frame_details_panel.h"
#include "panels/line_envelope.h"
#include "panels/panel_table.h"
#include "panels/room_panel.h"
#include "panels/scan_panel.h"
#include "panels/series_panel.h"
#include "run_facts.h"
#include "run_model.h"
#include "test_support.h"
#include "timeline_widget.h"

namespace apfm::plotter {

namespace {

const QString kPaperRun = QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json");
const QString kPaperRoom = QStringLiteral(APFM_SAMPLES_DIR "/rooms/paper_room.json");

/// Where value `value` of the chart in `view` is drawn, in the view's viewport coordinates.
QPoint pixelOf(QChartView* view, const QPointF& value) {
  QChart* chart = view->chart();
  return view->mapFromScene(chart->mapToScene(chart->mapToPosition(value)));
}

/// A wheel turn of `clicks` notches at `pos` of the viewport, with `modifiers` held.
void wheel(QChartView* view, const QPoint& pos, int clicks, Qt::KeyboardModifiers modifiers = {}) {
  QWheelEvent event(QPointF(pos), QPointF(view->viewport()->mapToGlobal(pos)), QPoint(),
                    QPoint(0, 120 * clicks), Qt::NoButton, modifiers, Qt::NoScrollPhase, false);
  QApplication::sendEvent(view->viewport(), &event);
}

QValueAxis* axisOf(QChartView* view, Qt::Orientation orientation) {
  return qobject_cast<QValueAxis*>(view->chart()->axes(orientation).value(0));
}

/// A window on the paper run, shown (the mouse needs laid-out charts).
void openShown(MainWindow& window, const QString& path = kPaperRun) {
  window.resize(1600, 1000);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, path));
  QApplication::processEvents();
}

/// The paper run re-solved with the Gaussian kernel (what `apfm resolve --kernel gaussian` writes).
apfm::Run gaussianOf(const apfm::Run& run) {
  apfm::Parameters params =
      run.meta && run.meta->parameters ? *run.meta->parameters : apfm::Parameters{};
  params.kernel = "gaussian";
  return apfm::resolveRun(run, params, "test");
}

}  // namespace

/// The plotter as an analysis tool: comparisons, the Series panel, values under the mouse, zoom,
/// how runs end, and the one way of writing a frame number.
class AnalysisTest : public QObject {
  Q_OBJECT

 private slots:
  void hoverReadsTheValuesUnderTheMouse();
  void wheelZoomsOneAxisOrBothAndDoubleClickFits();
  void dragPans();
  void clickOnTheSeriesMovesTheTimeline();
  void seriesPanelHasALinePerRun();
  void lineEnvelopeKeepsWhatAPixelShows();
  void seriesOfALongRunIsItsEnvelopeUntilZoomed();
  void comparisonMatchesByIndexWhenScansAreShared();
  void comparisonMatchesByTimeOtherwise();
  void runsAreRenamedInTheDetails();
  void collisionIsMarkedAndSaid();
  void endLabelsOfRunsEndingAlikeStackOnlyWhenBothShow();
  void wallAheadIsSaidAsPeopleReadIt();
  void frameNumberIsWrittenOneWay();
  void aValueRoundingToZeroHasNoMinus();
  void liveRangeAxisFollowsTheSensor();
  void panelTableDrivesDocksAndMenu();
  void seriesExportWritesTheTable();
  void comparisonExportWritesOneForcesTable();
  void clearanceIsTheRobotModelsFootprint();
};

void AnalysisTest::hoverReadsTheValuesUnderTheMouse() {
  MainWindow window;
  openShown(window);
  ForcesPanel* forces = window.forcesPanel();
  QChartView* view = forces->currentView();
  const QPointF sample = forces->totalSeries()->at(200);
  QTest::mouseMove(view->viewport(), pixelOf(view, QPointF(sample.x(), 1.0)));
  const QString text = forces->currentInteraction()->hoverText();
  QVERIFY2(text.contains(QStringLiteral("total: %1").arg(QString::number(sample.y(), 'g', 4))),
           qPrintable(text));
  const QPointF rep = forces->repulsiveSeries()->at(200);
  QVERIFY2(text.contains(QStringLiteral("repulsive: %1").arg(QString::number(rep.y(), 'g', 4))),
           qPrintable(text));
  // Outside the plot area there is no read-out.
  QTest::mouseMove(view->viewport(), QPoint(1, 1));
  QVERIFY(forces->currentInteraction()->hoverText().isEmpty());
}

void AnalysisTest::wheelZoomsOneAxisOrBothAndDoubleClickFits() {
  MainWindow window;
  openShown(window);
  ForcesPanel* forces = window.forcesPanel();
  QChartView* view = forces->currentView();
  QValueAxis* x = axisOf(view, Qt::Horizontal);
  QValueAxis* y = axisOf(view, Qt::Vertical);
  const double x_span = x->max() - x->min();
  const double y_span = y->max() - y->min();
  const double y_max = y->max();
  const QPoint centre = pixelOf(view, QPointF(0.0, y_max / 2));

  wheel(view, centre, 1);  // both axes
  QVERIFY(x->max() - x->min() < x_span * 0.9);
  QVERIFY(y->max() - y->min() < y_span * 0.9);
  QVERIFY(x->min() < 0.0 && x->max() > 0.0);  // about the mouse
  QVERIFY(forces->currentInteraction()->isZoomed());
  // A zoomed chart keeps its axes while scrubbing.
  const double zoomed_x_min = x->min();
  window.model()->setCurrentIndex(5);
  QCOMPARE(x->min(), zoomed_x_min);

  QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, centre);
  QCOMPARE(x->max() - x->min(), x_span);
  QCOMPARE(y->max(), y_max);
  QVERIFY(!forces->currentInteraction()->isZoomed());

  wheel(view, centre, 2, Qt::ShiftModifier);  // the angle axis only
  QVERIFY(x->max() - x->min() < x_span * 0.9);
  QCOMPARE(y->max() - y->min(), y_span);
  QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, centre);
  wheel(view, centre, -1, Qt::ControlModifier);  // the magnitude axis only, out
  QCOMPARE(x->max() - x->min(), x_span);
  QVERIFY(y->max() - y->min() > y_span * 1.1);
}

void AnalysisTest::dragPans() {
  MainWindow window;
  openShown(window);
  QChartView* view = window.scanPanel()->currentView();
  QValueAxis* x = axisOf(view, Qt::Horizontal);
  const double min_before = x->min();
  const QPoint from = pixelOf(view, QPointF(0.0, 0.5));
  const QPoint to = pixelOf(view, QPointF(-60.0, 0.5));
  QTest::mousePress(view->viewport(), Qt::LeftButton, {}, from);
  QTest::mouseMove(view->viewport(), to);
  QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, to);
  // Dragging to the left by 60 degrees shows 60 degrees more on the right.
  QVERIFY2(std::abs(x->min() - (min_before + 60.0)) < 1.0, qPrintable(QString::number(x->min())));
  QVERIFY(window.scanPanel()->currentInteraction()->isZoomed());
}

void AnalysisTest::clickOnTheSeriesMovesTheTimeline() {
  MainWindow window;
  openShown(window);
  // Its tab beside the forces, chosen as a user would.
  SeriesPanel* series = raisedSeries(window);
  QVERIFY(series->isOnScreen());
  QChartView* view = series->metricView(SeriesPanel::SafeAngle);
  QValueAxis* y = axisOf(view, Qt::Vertical);
  const double mid_y = (y->min() + y->max()) / 2;
  // The paper run has times: the x axis is in seconds.
  QVERIFY(series->xInSeconds());
  const auto at = [&](int frame) { return pixelOf(view, QPointF(series->xOfFrame(frame), mid_y)); };
  QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at(10));
  QCOMPARE(window.model()->currentIndex(), 10);
  QCOMPARE(series->cursorSeries(SeriesPanel::SafeAngle)->at(0).x(), series->xOfFrame(10));
  // A drag keeps moving it.
  QTest::mousePress(view->viewport(), Qt::LeftButton, {}, at(4));
  QCOMPARE(window.model()->currentIndex(), 4);
  QTest::mouseMove(view->viewport(), at(20));
  QCOMPARE(window.model()->currentIndex(), 20);
  QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, at(20));
  // The hover read-out names the run and its value at that frame.
  const auto& facts = series->facts().frames;
  QTest::mouseMove(view->viewport(), at(7));
  const QString text = series->interactionOf(view)->hoverText();
  // The axis "time (s)" reads as a time with its unit (the read-outs take units from the titles).
  QVERIFY2(text.startsWith(QLatin1String("time: ")) &&
               text.section(QLatin1Char('\n'), 0, 0).endsWith(QLatin1String(" s")),
           qPrintable(text));
  QVERIFY2(text.contains(QStringLiteral("paper_room.json: %1")
                             .arg(QString::number(*facts[7].safe_angle_deg, 'g', 4))),
           qPrintable(text));
}

void AnalysisTest::seriesPanelHasALinePerRun() {
  MainWindow window;
  openShown(window);
  SeriesPanel* series = raisedSeries(window);
  const apfm::Run& run = window.model()->run();
  // The safe direction over time is the frames' own.
  QLineSeries* safe = series->runSeries(SeriesPanel::SafeAngle, 0);
  QCOMPARE(safe->count(), window.model()->frameCount());
  for (int i = 0; i < safe->count(); ++i) {
    QCOMPARE(safe->at(i).y(), *apfm::recordedSafeAngleDeg(run.frames[static_cast<std::size_t>(i)]));
  }
  // A room: the clearance is there, and positive for a run that reached its goal.
  QLineSeries* clearance = series->runSeries(SeriesPanel::Clearance, 0);
  QCOMPARE(clearance->count(), window.model()->frameCount());
  for (const QPointF& p : clearance->points()) QVERIFY(p.y() > 0.0);
  series->setMetricVisible(SeriesPanel::Obstacles, true);
  QVERIFY(series->metricView(SeriesPanel::Obstacles)->isVisible());
  series->setMetricVisible(SeriesPanel::Obstacles, false);
  QVERIFY(!series->metricView(SeriesPanel::Obstacles)->isVisible());

  window.model()->addComparison(gaussianOf(run), QStringLiteral("gaussian"));
  QLineSeries* other = series->runSeries(SeriesPanel::SafeAngle, 1);
  QVERIFY(other);
  QCOMPARE(other->count(), window.model()->frameCount());
  QCOMPARE(other->name(), QStringLiteral("gaussian"));
  QCOMPARE(other->pen().color(), Theme::runColour(1));
}

void AnalysisTest::lineEnvelopeKeepsWhatAPixelShows() {
  QList<QPointF> line;
  for (int i = 0; i < 10; ++i) line.append(QPointF(i, i % 3));
  QCOMPARE(lineEnvelope(line, 0, 9, 5), line);  // short enough: unchanged
  line.clear();
  for (int i = 0; i < 1000; ++i) line.append(QPointF(i, std::sin(i * 0.37) + (i == 613 ? 5 : 0)));
  const QList<QPointF> all = lineEnvelope(line, 0, 999, 50);
  QVERIFY(all.size() <= 104);
  QCOMPARE(all.front(), line.front());
  QCOMPARE(all.back(), line.back());
  QVERIFY(all.contains(QPointF(613, line[613].y())));  // the spike stays
  QVERIFY(std::is_sorted(all.begin(), all.end(),
                         [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); }));
  // Each bucket of 20 keeps its own lowest and highest point.
  for (int b = 0; b < 50; ++b) {
    const auto first = line.begin() + 20 * b;
    const auto [low, high] = std::minmax_element(
        first, first + 20, [](const QPointF& p, const QPointF& q) { return p.y() < q.y(); });
    QVERIFY(all.contains(*low) && all.contains(*high));
  }
  // A view of 100..199: the points in it, and the one just beyond each side.
  const QList<QPointF> view = lineEnvelope(line, 100, 199, 50);
  QCOMPARE(view.size(), 102);
  QCOMPARE(view.front(), line[99]);
  QCOMPARE(view.back(), line[200]);
}

void AnalysisTest::seriesOfALongRunIsItsEnvelopeUntilZoomed() {
  MainWindow window;
  window.resize(1600, 1000);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  apfm::Run run;
  constexpr int kFrames = 6000;
  for (int i = 0; i < kFrames; ++i) {
    // No times: the x axis counts frames, which the zoom below is measured in.
    apfm::Frame f;
    f.safe_angle_deg = std::fmod(7.0 * i, 170.0) - 85.0;
    run.frames.push_back(f);
  }
  window.model()->setRun(run, QStringLiteral("long"));
  SeriesPanel* series = raisedSeries(window);
  QLineSeries* safe = series->runSeries(SeriesPanel::SafeAngle, 0);
  QVERIFY(safe->count() < kFrames);
  QVERIFY(safe->count() >= 2048);
  double low = 1e9, high = -1e9;
  for (const QPointF& p : safe->points()) {
    low = std::min(low, p.y());
    high = std::max(high, p.y());
  }
  QCOMPARE(low, -85.0);
  QCOMPARE(high, 84.0);
  // Zoomed in to fewer frames than the envelope's points: every frame in view is drawn.
  QChartView* view = series->metricView(SeriesPanel::SafeAngle);
  QValueAxis* x = axisOf(view, Qt::Horizontal);
  const QPoint centre = view->viewport()->rect().center();
  for (int turn = 0; turn < 8 && x->max() - x->min() > 2000; ++turn) {
    wheel(view, centre, 1, Qt::ShiftModifier);
  }
  QVERIFY(x->max() - x->min() <= 2000);
  int in_view = 0;
  for (const QPointF& p : safe->points()) in_view += p.x() >= x->min() && p.x() <= x->max();
  const int frames_in_view = static_cast<int>(std::floor(x->max()) - std::ceil(x->min())) + 1;
  QCOMPARE(in_view, frames_in_view);
}

void AnalysisTest::comparisonMatchesByIndexWhenScansAreShared() {
  MainWindow window;
  openShown(window);
  RunModel* model = window.model();
  const apfm::Run gaussian = gaussianOf(model->run());
  QVERIFY(sharesScans(model->run(), gaussian));
  model->addComparison(gaussian, QStringLiteral("gaussian"));
  QCOMPARE(model->runCount(), 2);
  QVERIFY(model->comparisons().front().by_index);
  model->setCurrentIndex(9);
  QCOMPARE(model->comparisons().front().matched, 9);
  QCOMPARE(window.forcesPanel()->comparedTotalSeries(0)->points(),
           fieldPoints(gaussian.frames[9].total));
  const double safe = *apfm::recordedSafeAngleDeg(gaussian.frames[9]);
  QCOMPARE(window.forcesPanel()->comparedSafeMarker(0)->at(0).x(), safe);
  // Shared scans are not drawn twice.
  QVERIFY(!window.scanPanel()->comparedScanSeries(0));
  // The details put both side by side; the status bar says both.
  QTableWidget* runs = window.detailsPanel()->runsTable();
  QCOMPARE(runs->rowCount(), 2);
  QCOMPARE(runs->item(1, 2)->text(), QString::number(safe, 'f', 1));
  const QList<QLabel*> labels = window.statusBar()->findChildren<QLabel*>();
  QVERIFY(std::any_of(labels.begin(), labels.end(), [&](QLabel* label) {
    return label->text().contains(QStringLiteral("gaussian %1°").arg(safe, 0, 'f', 1));
  }));
  // The room draws the second trajectory in its colour.
  QVERIFY(window.roomPanel()->comparedPath(0));
  QCOMPARE(window.roomPanel()->comparedPath(0)->pen().color(), Theme::runColour(1));
}

void AnalysisTest::comparisonMatchesByTimeOtherwise() {
  MainWindow window;
  openShown(window);
  RunModel* model = window.model();
  // Another run: every other frame, its scans changed, its times half a step later.
  apfm::Run other;
  const auto& frames = model->run().frames;
  for (std::size_t i = 0; i < frames.size(); i += 2) {
    apfm::Frame f = frames[i];
    f.time_s = *f.time_s + 0.05;
    for (double& r : f.scan->ranges_m) r *= 0.9;
    other.frames.push_back(f);
  }
  QVERIFY(!sharesScans(model->run(), other));
  model->addComparison(other, QStringLiteral("other"));
  QVERIFY(!model->comparisons().front().by_index);
  for (int i = 0; i < model->frameCount(); ++i) {
    model->setCurrentIndex(i);
    const double t = *frames[static_cast<std::size_t>(i)].time_s;
    int expected = -1;
    for (std::size_t k = 0; k < other.frames.size(); ++k) {
      if (*other.frames[k].time_s <= t) expected = static_cast<int>(k);
    }
    QCOMPARE(model->comparisons().front().matched, expected);
  }
  QCOMPARE(model->comparisons().front().matched, static_cast<int>(other.frames.size()) - 1);
  // Scans that differ are overlaid.
  QLineSeries* scan = window.scanPanel()->comparedScanSeries(0);
  QVERIFY(scan);
  QCOMPARE(scan->count(), static_cast<int>(other.frames.back().scan->size()));
  QCOMPARE(scan->pen().color(), Theme::runColour(1));
}

void AnalysisTest::runsAreRenamedInTheDetails() {
  MainWindow window;
  openShown(window);
  RunModel* model = window.model();
  QCOMPARE(model->runName(0), QStringLiteral("paper_room.json"));
  model->addComparison(gaussianOf(model->run()), QStringLiteral("paper_room_gaussian.json"));
  QTableWidget* runs = window.detailsPanel()->runsTable();
  QVERIFY(runs->isVisible());
  runs->item(1, 0)->setText(QStringLiteral("Gaussian"));
  QCOMPARE(model->runName(1), QStringLiteral("Gaussian"));
  QCOMPARE(window.forcesPanel()->comparedTotalSeries(0)->name(), QStringLiteral("total, Gaussian"));
  QVERIFY(window.windowTitle().contains(QStringLiteral("Gaussian")));
}

void AnalysisTest::collisionIsMarkedAndSaid() {
  apfm::Run run = apfm::readForcesFile(kPaperRun.toStdString());
  run.meta->status = "collision";
  // The robot stopped against the last cylinder of the paper's room, touching its left side.
  nlohmann::json first;
  for (const nlohmann::json& o : run.meta->room.at("obstacles")) {
    if (o.at("type") == "cylinder") first = o;
  }
  QVERIFY(first.is_object());
  const double cx = first.at("x").get<double>();
  const double cy = first.at("y").get<double>();
  const double r = first.at("radius").get<double>();
  const double robot = run.meta->parameters->robot_width / 2;
  apfm::Pose2D end{cx - r - robot, cy, 0.0};
  run.meta->final_pose = end;
  run.frames.back().pose_world = end;
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("collided.json"));
  apfm::writeForcesFile(path.toStdString(), run);

  MainWindow window;
  openShown(window, path);
  window.model()->setCurrentIndex(window.model()->frameCount() - 1);
  RoomPanel* room = window.roomPanel();
  QVERIFY(room->contactPoint());
  QVERIFY(std::abs(room->contactPoint()->x() - (cx - r)) < 0.01);
  QVERIFY(std::abs(room->contactPoint()->y() - cy) < 0.02);
  QCOMPARE(room->endText(), QStringLiteral("collision"));
  QVERIFY(window.detailsPanel()->statusLabel()->text().contains(QStringLiteral("collision")));
  const QList<QLabel*> labels = window.statusBar()->findChildren<QLabel*>();
  QVERIFY(std::any_of(labels.begin(), labels.end(), [](QLabel* label) {
    return label->text().contains(QStringLiteral("collision"));
  }));
}

void AnalysisTest::endLabelsOfRunsEndingAlikeStackOnlyWhenBothShow() {
  MainWindow window;
  openShown(window);
  RunModel* model = window.model();
  // A second run that ends where the first does: their labels would overlap.
  model->addComparison(gaussianOf(model->run()), QStringLiteral("twin"));
  RoomPanel* room = window.roomPanel();
  QGraphicsSimpleTextItem* twin = room->comparedEndLabel(0);
  QVERIFY(twin);
  QVERIFY(twin->isVisible());
  QVERIFY(!room->endText().isEmpty());
  // Before the main run's last frame its label is hidden: the twin's takes the first row.
  model->setCurrentIndex(model->frameCount() / 2);
  QCOMPARE(twin->transform().dy(), 0.0);
  // At the last frame both show: the twin's moves a row down, below the main run's.
  model->setCurrentIndex(model->frameCount() - 1);
  QVERIFY2(twin->transform().dy() > 0.0, qPrintable(QString::number(twin->transform().dy())));
  // And back up when the main run's label hides again.
  model->setCurrentIndex(0);
  QCOMPARE(twin->transform().dy(), 0.0);
}

void AnalysisTest::wallAheadIsSaidAsPeopleReadIt() {
  QCOMPARE(RunModel::statusText("reached_wall_ahead"), QStringLiteral("reached (wall ahead)"));
  QCOMPARE(RunModel::statusText("max_steps"), QStringLiteral("max steps"));
  QCOMPARE(RunModel::statusText("stuck"), QStringLiteral("stuck"));
  MainWindow window;
  openShown(window);
  QCOMPARE(window.detailsPanel()->statusLabel()->text(), QStringLiteral("reached"));
}

void AnalysisTest::frameNumberIsWrittenOneWay() {
  MainWindow window;
  openShown(window);
  window.model()->setCurrentIndex(11);
  QCOMPARE(window.model()->frameText(11), QStringLiteral("11 / 27"));
  const QList<QLabel*> details = window.detailsPanel()->findChildren<QLabel*>();
  QVERIFY(std::any_of(details.begin(), details.end(),
                      [](QLabel* l) { return l->text() == QStringLiteral("11 / 27"); }));
  const QList<QLabel*> status = window.statusBar()->findChildren<QLabel*>();
  QVERIFY(std::any_of(status.begin(), status.end(),
                      [](QLabel* l) { return l->text() == QStringLiteral("Frame 11 / 27"); }));
  const QList<QLabel*> timeline = window.timeline()->findChildren<QLabel*>();
  QVERIFY(std::any_of(timeline.begin(), timeline.end(),
                      [](QLabel* l) { return l->text() == QStringLiteral("/ 27"); }));
}

void AnalysisTest::aValueRoundingToZeroHasNoMinus() {
  QCOMPARE(fixedText(-0.04, 1), QStringLiteral("0.0"));
  QCOMPARE(fixedText(-0.0, 3), QStringLiteral("0.000"));
  QCOMPARE(fixedText(-1e-15, 0), QStringLiteral("0"));
  QCOMPARE(fixedText(-0.06, 1), QStringLiteral("-0.1"));
  QCOMPARE(fixedText(12.345, 2), QStringLiteral("12.35"));
  // The details and the status bar say a safe direction of -1e-12° as 0.0°.
  MainWindow window;
  openShown(window);
  apfm::Run run = window.model()->run();
  for (apfm::Frame& f : run.frames) f.safe_angle_deg = -1e-12;
  window.model()->setRun(std::move(run), QStringLiteral("near_zero.json"));
  window.model()->setCurrentIndex(1);
  const QList<QLabel*> labels = window.findChildren<QLabel*>();
  const QRegularExpression negative_zero(QStringLiteral("-0(\\.0+)?(?![0-9.])"));
  bool said = false;
  for (const QLabel* label : labels) {
    // "-0.0" or "-0.000" alone, not "-0.034"
    QVERIFY2(!label->text().contains(negative_zero), qPrintable(label->text()));
    said = said || label->text().contains(QStringLiteral("Safe direction 0.0°"));
  }
  QVERIFY(said);
}

void AnalysisTest::liveRangeAxisFollowsTheSensor() {
  MainWindow window;
  window.openFile(kPaperRoom);
  LiveSession* session = window.live()->session();
  QVERIFY(session->isActive());
  QVERIFY(session->step());
  QVERIFY(session->step());
  const apfm::Frame* frame = window.model()->currentFrame();
  QVERIFY(frame && frame->scan);
  const double range_max = window.model()->rangeMaxM();
  QValueAxis* axis = window.scanPanel()->rangeAxis();
  QVERIFY2(axis->max() >= range_max && axis->max() < range_max * 1.5,
           qPrintable(QStringLiteral("%1 for %2").arg(axis->max()).arg(range_max)));
  // A sensor of another range moves the axis with it.
  apfm::Frame far = *frame;
  far.scan->range_max_m = 12.0;
  for (double& r : far.scan->ranges_m) r = std::min(r, 0.5);
  RunModel replay;
  ScanPanel panel(&replay);
  replay.setRun(apfm::Run{}, QString());
  replay.appendFrame(far);
  QVERIFY2(panel.rangeAxis()->max() >= 12.0, qPrintable(QString::number(panel.rangeAxis()->max())));
}

void AnalysisTest::panelTableDrivesDocksAndMenu() {
  MainWindow window;
  QMenu* view = nullptr;
  for (QAction* action : window.menuBar()->actions()) {
    if (action->text() == QStringLiteral("&View")) view = action->menu();
  }
  QVERIFY(view);
  for (const PanelSpec& spec : panelTable()) {
    auto* dock = window.findChild<QDockWidget*>(spec.name + QStringLiteral("Dock"));
    QVERIFY2(dock, qPrintable(spec.name));
    QCOMPARE(dock->widget(), window.panel(spec.name));
    QVERIFY(view->actions().contains(dock->toggleViewAction()));
  }
  QVERIFY(exportablePanelNames().contains(QStringLiteral("series")));
  QVERIFY(!exportablePanelNames().contains(QStringLiteral("details")));
}

void AnalysisTest::seriesExportWritesTheTable() {
  QTemporaryDir dir;
  ExportOptions options;
  options.input = kPaperRun;
  options.export_dir = dir.path();
  options.panels = {QStringLiteral("series")};
  options.formats = {QStringLiteral("csv"), QStringLiteral("png")};
  QString out_text, err_text;
  QTextStream out(&out_text), err(&err_text);
  QCOMPARE(runExport(options, out, err), 0);
  QFile csv(dir.filePath(QStringLiteral("series.csv")));
  QVERIFY(csv.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
  QCOMPARE(lines.front(),
           QStringLiteral("frame,time_s,safe_angle_deg,min_range_m,obstacles,repulsive_peak,"
                          "clearance_m"));
  QCOMPARE(lines.size(), 1 + 28);
  const QStringList row = lines[5].split(',');
  QCOMPARE(row[0], QStringLiteral("4"));
  const apfm::Run run = apfm::readForcesFile(kPaperRun.toStdString());
  QCOMPARE(row[2].toDouble(), *apfm::recordedSafeAngleDeg(run.frames[4]));
  QVERIFY(!row[6].isEmpty());  // the recording has a room
  QImage figure(dir.filePath(QStringLiteral("series.png")));
  QVERIFY(!figure.isNull());
  // Only the one table and figure: the series are not per frame.
  QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 2);
}

void AnalysisTest::comparisonExportWritesOneForcesTable() {
  QTemporaryDir dir;
  const apfm::Run run = apfm::readForcesFile(kPaperRun.toStdString());
  const apfm::Run gaussian = gaussianOf(run);
  const QString other = dir.filePath(QStringLiteral("gaussian.json"));
  apfm::writeForcesFile(other.toStdString(), gaussian);
  ExportOptions options;
  options.input = kPaperRun;
  options.compare = {other};
  options.export_dir = dir.filePath(QStringLiteral("out"));
  options.panels = {QStringLiteral("forces")};
  options.formats = {QStringLiteral("csv"), QStringLiteral("png")};
  options.frames = QStringLiteral("3");
  QString out_text, err_text;
  QTextStream out(&out_text), err(&err_text);
  QCOMPARE(runExport(options, out, err), 0);
  QFile csv(QDir(options.export_dir).filePath(QStringLiteral("frame_0003_forces.csv")));
  QVERIFY(csv.open(QIODevice::ReadOnly));
  const QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
  QCOMPARE(lines.front(), QStringLiteral("angle_deg,repulsive_1,attractive_1,total_1,repulsive_2,"
                                         "attractive_2,total_2"));
  QCOMPARE(lines.size(), 1 + static_cast<int>(run.frames[3].total.size()));
  // The first row is the smallest angle of both runs' fields.
  const auto smallest = [](const apfm::FieldSeries& field) {
    return std::min_element(field.begin(), field.end(),
                            [](const auto& a, const auto& b) { return a.angle_deg < b.angle_deg; })
        ->magnitude;
  };
  const QStringList row = lines[1].split(',');
  QCOMPARE(row[3].toDouble(), smallest(run.frames[3].total));
  QCOMPARE(row[6].toDouble(), smallest(gaussian.frames[3].total));
  // The figure overlays the second run: its colour is in the plot.
  const QImage figure(QDir(options.export_dir).filePath(QStringLiteral("frame_0003_forces.png")));
  QVERIFY(hasColour(figure, Theme::runColour(1)));
}

void AnalysisTest::clearanceIsTheRobotModelsFootprint() {
  // A wall whose face is x = 1; the robot at the origin, first facing it, then turned to +y.
  apfm::sim::Room room;
  room.addObstacle(std::make_shared<apfm::sim::Box>(Eigen::Vector2d(1.05, 0.0), 0.1, 4.0, 0.0));
  apfm::Run run = apfm::readForcesFile(kPaperRun.toStdString());
  run.frames.resize(2);
  run.frames[0].pose_world = apfm::Pose2D{0.0, 0.0, 0.0};
  run.frames[1].pose_world = apfm::Pose2D{0.0, 0.0, 1.5707963267948966};
  run.meta->room = apfm::sim::roomToJson(room);
  apfm::Parameters jackal;
  jackal.robot = apfm::robotModelByName("jackal");
  jackal.robot_width = jackal.robot.width_m;  // 0.33, as naming the robot sets it
  const RunFacts facts = runFacts(run, jackal, true);
  QVERIFY(facts.has_room);
  // The Jackal's rectangle (0.42 x 0.33 m about its origin): first its front side, 0.21 m ahead,
  // faces the wall; turned to +y, its right side, 0.165 m out, does. The disc of robot_width
  // would say 0.835 both times.
  QVERIFY(std::abs(*facts.frames[0].clearance_m - (1.0 - 0.21)) < 1e-12);
  QVERIFY(std::abs(*facts.frames[1].clearance_m - (1.0 - 0.165)) < 1e-12);
  // The paper's Burger is the disc of robot_width (0.2): 0.9 whichever way it faces.
  const RunFacts burger = runFacts(run, apfm::Parameters{}, true);
  QVERIFY(std::abs(*burger.frames[0].clearance_m - 0.9) < 1e-12);
  QVERIFY(std::abs(*burger.frames[1].clearance_m - 0.9) < 1e-12);
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::AnalysisTest)
#include "analysis_test.moc"
