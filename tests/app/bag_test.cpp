// ROS 2 bags opened in the window the way a user opens them (MainWindow::openFile, the path of
// File → Open, drag and drop and the command line, through the RunLoader off the GUI thread):
// every storage a bag comes in, then what the panels show of it.
#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineSeries>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "apfm/bag/run_reader.h"
#include "apfm/run_resolver.h"
#include "cdr_builder.h"
#include "frame_matching.h"
#include "live/changed_frames_strip.h"
#include "live/live_controller.h"
#include "live/what_if.h"
#include "main_window.h"
#include "panels/parameters_panel.h"
#include "panels/scan_panel.h"
#include "panels/series_panel.h"
#include "run_facts.h"
#include "run_loader.h"
#include "run_model.h"
#include "run_summary.h"
#include "sqlite_bag_fixture.h"
#include "test_support.h"

namespace apfm::plotter {
namespace {

namespace bagtest = apfm::bag::test;

constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;
constexpr int kScans = 12;
constexpr int kBeams = 360;

// Twelve 360-beam scans at 10 Hz with a wall ahead (beams 170-189) that comes 5 cm closer each
// scan from 0.8 m, odometry at 20 Hz moving x = t, a Twist topic beside them (a bag has more than
// scans).
std::vector<bagtest::FixtureMessage> turtleMessages() {
  std::vector<bagtest::FixtureMessage> m;
  const float inc = static_cast<float>(2.0 * M_PI / kBeams);
  for (int k = 0; k < kScans; ++k) {
    std::vector<float> ranges(kBeams, 3.0f);
    for (int i = 170; i < 190; ++i) ranges[static_cast<std::size_t>(i)] = 0.8f - 0.05f * k;
    ranges[10] = std::numeric_limits<float>::infinity();  // no return
    m.push_back({1, kT0 + k * 100'000'000 + 1000,
                 bagtest::laserScanCdr(false, false, 1'700'000'000,
                                       static_cast<std::uint32_t>(k * 100'000'000),
                                       static_cast<float>(-M_PI) + inc, inc, ranges)});
  }
  for (int j = 0; j < 2 * kScans; ++j) {
    m.push_back({2, kT0 + j * 50'000'000,
                 bagtest::odometryCdr(false, false, 1'700'000'000,
                                      static_cast<std::uint32_t>(j * 50'000'000), 0.05 * j, 0, 0)});
  }
  m.push_back(
      {3, kT0,
       bagtest::CdrBuilder(false, false).f64(0.1).f64(0).f64(0).f64(0).f64(0).f64(0).bytes()});
  return m;
}

const std::vector<bagtest::FixtureTopic> kTopics = {{1, "/scan", "sensor_msgs/msg/LaserScan"},
                                                    {2, "/odom", "nav_msgs/msg/Odometry"},
                                                    {3, "/cmd_vel", "geometry_msgs/msg/Twist"}};

void writeMetadata(const QString& dir, const QString& file) {
  std::ofstream y((dir + QStringLiteral("/metadata.yaml")).toStdString());
  y << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
       "  relative_file_paths:\n    - "
    << file.toStdString()
    << "\n  duration:\n    nanoseconds: 1100000000\n  starting_time:\n"
       "    nanoseconds_since_epoch: "
    << kT0
    << "\n  message_count: 37\n  topics_with_message_count: []\n"
       "  compression_format: \"\"\n  compression_mode: \"\"\n";
}

QString npmBag(const char* name) {
  return QStringLiteral(APFM_NPM_BAGS_DIR "/") + QLatin1String(name);
}

// `frames` 360-beam scans at 10 Hz without fields (as a bag's): a wall ahead that comes and goes,
// a post to the left that moves round, the robot driving along x.
apfm::Run unsolvedRun(int frames) {
  apfm::Run run;
  for (int k = 0; k < frames; ++k) {
    apfm::Scan scan;
    scan.angle_min_rad = -M_PI + 2.0 * M_PI / kBeams;
    scan.increment_rad = 2.0 * M_PI / kBeams;
    scan.range_max_m = 3.5;
    scan.ranges_m.assign(kBeams, 3.0 + 0.001 * (k % 7));
    for (int i = 170; i < 190; ++i) {
      scan.ranges_m[static_cast<std::size_t>(i)] = 0.4 + 0.3 * std::abs(std::sin(0.01 * k));
    }
    const int post = 200 + (k * 3) % 120;
    for (int i = post; i < post + 8; ++i) scan.ranges_m[static_cast<std::size_t>(i)] = 0.9;
    scan.ranges_m[static_cast<std::size_t>(k % kBeams)] = INFINITY;
    apfm::Frame frame;
    frame.scan = std::move(scan);
    frame.time_s = 0.1 * k;
    frame.pose_world = apfm::Pose2D{0.01 * k, 0.0, 0.0};
    run.frames.push_back(std::move(frame));
  }
  return run;
}

bool sameFacts(const FrameFacts& a, const FrameFacts& b) {
  return a.frame == b.frame && a.time_s == b.time_s && a.safe_angle_deg == b.safe_angle_deg &&
         a.min_range_m == b.min_range_m && a.far_range_m == b.far_range_m &&
         a.obstacles == b.obstacles && a.repulsive_peak == b.repulsive_peak &&
         a.field_peak == b.field_peak && a.clearance_m == b.clearance_m &&
         a.safe_rate == b.safe_rate && a.has_pose == b.has_pose;
}

bool sameReadings(const apfm::Scan& a, const apfm::Scan& b) {
  return a.angle_min_rad == b.angle_min_rad && a.increment_rad == b.increment_rad &&
         a.range_max_m == b.range_max_m &&
         std::equal(a.ranges_m.begin(), a.ranges_m.end(), b.ranges_m.begin(), b.ranges_m.end(),
                    [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); });
}

}  // namespace

class BagTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("APFM-tests"));
    QCoreApplication::setApplicationName(QStringLiteral("apfm-plotter-bag-tests"));
    QVERIFY(dir_.isValid());
    const QString folder = dir_.filePath(QStringLiteral("turtle_bag"));
    QVERIFY(QDir().mkpath(folder));
    bagtest::writeSqliteBag((folder + QStringLiteral("/turtle_bag_0.db3")).toStdString(), 4,
                            kTopics, turtleMessages());
    writeMetadata(folder, QStringLiteral("turtle_bag_0.db3"));
    const QString v1 = dir_.filePath(QStringLiteral("schema1.db3"));
    bagtest::writeSqliteBag(v1.toStdString(), 1, kTopics, turtleMessages());
    bagtest::zstdFile(v1.toStdString(),
                      dir_.filePath(QStringLiteral("schema1.db3.zstd")).toStdString());
  }

  void bagOpensWithScanFieldsAndPath_data();
  void bagOpensWithScanFieldsAndPath();
  void scrubbingABagSolvesEachFrameShown();
  void compactScansShowWhatDoublesShow_data();
  void compactScansShowWhatDoublesShow();
  void bagSeriesAreTheSolvedFrames();
  void longRunMeasuredOnThreadsAsFrameByFrame();
  void cancelledMeasuringStops();
  void comparedBagIsSolvedToo();

 private:
  QTemporaryDir dir_;
};

void BagTest::bagOpensWithScanFieldsAndPath_data() {
  QTest::addColumn<QString>("path");
  QTest::addColumn<int>("frames");
  QTest::addColumn<int>("beams");
  QTest::addColumn<bool>("poses");
  const QString folder = dir_.filePath(QStringLiteral("turtle_bag"));
  QTest::newRow("bag folder (sqlite3)") << folder << kScans << kBeams << true;
  QTest::newRow("its metadata.yaml")
      << folder + QStringLiteral("/metadata.yaml") << kScans << kBeams << true;
  QTest::newRow("a single .db3 (schema 4)")
      << folder + QStringLiteral("/turtle_bag_0.db3") << kScans << kBeams << true;
  QTest::newRow(".db3 of schema 1, zstd FILE mode")
      << dir_.filePath(QStringLiteral("schema1.db3.zstd")) << kScans << kBeams << true;
  // Written by the reference MCAP writer (tests/npm/write_test_bags.js, the bag_npm_bags fixture).
  QTest::newRow(".mcap, zstd chunks, 270 deg 1081 beams")
      << npmBag("scans_zstd.mcap") << 20 << 1081 << true;
  QTest::newRow(".mcap, lz4 chunks") << npmBag("scans_lz4.mcap") << 20 << 1081 << true;
  QTest::newRow(".mcap without summary") << npmBag("scans_unindexed.mcap") << 20 << 1081 << true;
  QTest::newRow(".mcap without chunks, 360 beams")
      << npmBag("scans_360_unchunked.mcap") << 30 << 360 << true;
  QTest::newRow(".mcap without odometry") << npmBag("scans_no_odometry.mcap") << 10 << 360 << false;
}

void BagTest::bagOpensWithScanFieldsAndPath() {
  QFETCH(QString, path);
  QFETCH(int, frames);
  QFETCH(int, beams);
  QFETCH(bool, poses);
  MainWindow window;
  window.resize(1400, 900);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, path));
  RunModel* model = window.model();
  QCOMPARE(model->frameCount(), frames);
  QCOMPARE(model->currentIndex(), 0);
  QVERIFY(!model->run().meta);  // a bag, not a recording: solved here
  const apfm::Frame* frame = model->currentFrame();
  QVERIFY(frame && frame->scan);
  QCOMPARE(static_cast<int>(frame->scan->size()), beams);
  // The fields are solved as the frame is shown, one value per beam.
  const FrameSeries& series = model->currentSeries();
  QCOMPARE(series.total.size(), beams);
  QCOMPARE(series.repulsive.size(), beams);
  QCOMPARE(series.ranges_m.size(), beams);
  QVERIFY(series.safe_angle_deg.has_value());
  QVERIFY(series.max_magnitude > 0.0);
  // Solved, not read: the details say where the obstacles come from.
  QVERIFY(!series.obstacles_from_file);
  bool said = false;
  for (const QLabel* label : window.findChildren<QLabel*>()) {
    QVERIFY2(!label->text().contains(QStringLiteral("from the file")), qPrintable(label->text()));
    said = said || label->text().contains(QStringLiteral("detected from the scan"));
  }
  QVERIFY(said);
  QCOMPARE(model->extents().has_poses, poses);
  QVERIFY(model->extents().has_scans);
  // The scan panel draws the scan.
  const QImage image = window.scanPanel()->grab().toImage();
  QVERIFY(!image.isNull());
  QVERIFY2(inkPixels(image, image.rect(), image.pixelColor(2, 2)) > 500, "no scan drawn");
}

void BagTest::scrubbingABagSolvesEachFrameShown() {
  MainWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, dir_.filePath(QStringLiteral("turtle_bag"))));
  RunModel* model = window.model();
  // The wall ahead comes 5 cm closer each scan: the nearest obstacle of each frame says so.
  for (int k : {0, 5, 11}) {
    model->setCurrentIndex(k);
    const FrameSeries& s = model->currentSeries();
    QVERIFY(!s.obstacles.empty());
    double nearest = 1e9;
    for (const apfm::Obstacle& o : s.obstacles) nearest = std::min(nearest, o.distance_m);
    QVERIFY2(std::abs(nearest - (0.8 - 0.05 * k)) < 1e-6, qPrintable(QString::number(nearest)));
    const apfm::Frame* f = model->currentFrame();
    QVERIFY(f->time_s && f->pose_world);
    QVERIFY(std::abs(*f->time_s - 0.1 * k) < 1e-9);
    QVERIFY(std::abs(f->pose_world->x_m - 0.1 * k) < 1e-9);
  }
  QCOMPARE(model->run().start_time_ns.value_or(0), kT0);
}

void BagTest::compactScansShowWhatDoublesShow_data() {
  QTest::addColumn<QString>("path");
  QTest::newRow("bag folder (sqlite3)") << dir_.filePath(QStringLiteral("turtle_bag"));
  QTest::newRow(".mcap, 270 deg 1081 beams") << npmBag("scans_zstd.mcap");
  QTest::newRow(".mcap, 360 beams") << npmBag("scans_360_unchunked.mcap");
}

// The window keeps an opened bag's scans as float32 (Run::scans) and expands a frame's when it is
// used: every consumer must see what the bag's scans as doubles give.
void BagTest::compactScansShowWhatDoublesShow() {
  QFETCH(QString, path);
  MainWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, path));
  RunModel* model = window.model();
  const apfm::Run plain = apfm::bag::loadRun(path.toStdString());
  QCOMPARE(model->frameCount(), static_cast<int>(plain.frames.size()));
  QCOMPARE(model->run().scans.size(), plain.frames.size());
  QVERIFY(!model->run().frames.front().scan);  // not held as doubles
  RunModel reference;
  reference.setRun(plain, path);
  QCOMPARE(model->parameters(), reference.parameters());
  QCOMPARE(model->extents().max_magnitude, reference.extents().max_magnitude);
  QCOMPARE(model->extents().max_range_m, reference.extents().max_range_m);
  for (int k = 0; k < model->frameCount(); ++k) {
    model->setCurrentIndex(k);
    reference.setCurrentIndex(k);
    QVERIFY(model->currentFrame()->scan);
    QVERIFY2(sameReadings(*model->currentFrame()->scan, *reference.currentFrame()->scan),
             qPrintable(QString::number(k)));
    QCOMPARE(model->rangeMaxM(), reference.rangeMaxM());
    const FrameSeries& a = model->currentSeries();
    const FrameSeries& b = reference.currentSeries();
    QCOMPARE(a.total, b.total);
    QCOMPARE(a.repulsive, b.repulsive);
    QCOMPARE(a.safe_angle_deg, b.safe_angle_deg);
    QCOMPARE(a.obstacles.size(), b.obstacles.size());
    QCOMPARE(a.ranges_m.size(), b.ranges_m.size());
  }
  // The series panel's facts, frame matching against the doubles.
  const RunFacts fa = runFacts(model->run(), model->parameters(), model->hasRunParameters());
  const RunFacts fb = runFacts(plain, reference.parameters(), reference.hasRunParameters());
  QCOMPARE(fa.frames.size(), fb.frames.size());
  for (std::size_t i = 0; i < fa.frames.size(); ++i) {
    QCOMPARE(fa.frames[i].min_range_m, fb.frames[i].min_range_m);
    QCOMPARE(fa.frames[i].obstacles, fb.frames[i].obstacles);
    QVERIFY(fa.frames[i].min_range_m.has_value());
  }
  QVERIFY(sharesScans(model->run(), plain));
  QVERIFY(sharesScans(plain, model->run()));
  apfm::Run moved = plain;
  moved.frames[1].scan->ranges_m[0] += 0.5;
  QVERIFY(!sharesScans(model->run(), moved));

  // The what-if re-solves the stored scans as the doubles would be.
  LiveController* live = window.live();
  QVERIFY(live->whatIf()->hasRecorded());
  QSignalSpy done(live->whatIf(), &WhatIf::resolvedRun);
  live->applyParameters();
  QVERIFY(done.wait(60000));
  QCOMPARE(done.takeFirst().at(0).toString(), QString());
  const apfm::Run* resolved = live->whatIf()->resolved();
  QVERIFY(resolved && resolved->meta && resolved->meta->parameters);
  const apfm::Run expected = apfm::resolveRun(plain, *resolved->meta->parameters, "test");
  QCOMPARE(resolved->frames.size(), expected.frames.size());
  for (std::size_t i = 0; i < expected.frames.size(); ++i) {
    QVERIFY(resolved->frames[i].total == expected.frames[i].total);
    QVERIFY(sameReadings(*resolved->frames[i].scan, *expected.frames[i].scan));
  }
  QVERIFY(model->whatIf());
  QCOMPARE(model->whatIf()->series.total, model->currentSeries().total);
  // The same parameters: no frame turns elsewhere, though a bag records no safe direction.
  QCOMPARE(live->changedFramesStrip()->changedFrames().size(), std::size_t{0});
  // Other parameters: the frames marked are those whose direction differs from the one shown,
  // the bag solved with the window's parameters.
  const apfm::Parameters shown = *resolved->meta->parameters;
  live->parametersPanel()->spinBox(QStringLiteral("threshold"))->setValue(shown.threshold / 2);
  QVERIFY(done.wait(60000));
  apfm::Parameters other = shown;
  other.threshold = shown.threshold / 2;
  const auto changed = apfm::changedSafeDirections(apfm::resolveRun(plain, shown, "test"),
                                                   apfm::resolveRun(plain, other, "test"));
  QVERIFY(changed.size() < plain.frames.size());
  QCOMPARE(live->changedFramesStrip()->changedFrames(), changed);
}

// A bag's frames have no fields: the series over time are of the frames as the window solves and
// shows them, and the fixed axes cover every one of them.
void BagTest::bagSeriesAreTheSolvedFrames() {
  MainWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  const QString path = dir_.filePath(QStringLiteral("turtle_bag"));
  QVERIFY(loadAndWait(window, path));
  RunModel* model = window.model();
  const RunFacts& facts = model->facts();
  QCOMPARE(static_cast<int>(facts.frames.size()), kScans);
  double top = 0.0;
  for (int k = 0; k < kScans; ++k) {
    model->setCurrentIndex(k);
    const FrameSeries& s = model->currentSeries();
    const FrameFacts& f = facts.frames[static_cast<std::size_t>(k)];
    QVERIFY(f.safe_angle_deg.has_value());
    QCOMPARE(f.safe_angle_deg, s.safe_angle_deg);
    QCOMPARE(f.obstacles, static_cast<int>(s.obstacles.size()));
    double repulsive = 0.0;
    for (const QPointF& p : s.repulsive) repulsive = std::max(repulsive, p.y());
    QVERIFY(repulsive > 0.0);
    QCOMPARE(f.repulsive_peak, repulsive);
    QCOMPARE(f.field_peak, s.max_magnitude);
    top = std::max(top, s.max_magnitude);
    QVERIFY(k == 0 || f.safe_rate.has_value());
  }
  QCOMPARE(model->extents().max_magnitude, top);
  // Every frame has a point on the safe direction's and the peak's lines.
  SeriesPanel* series = raisedSeries(window);
  QCOMPARE(series->runSeries(SeriesPanel::SafeAngle, 0)->count(), kScans);
  QCOMPARE(series->runSeries(SeriesPanel::RepulsivePeak, 0)->count(), kScans);
  // Measured on the loader's thread as the model measures a run handed to it directly.
  RunModel reference;
  reference.setRun(apfm::bag::loadRun(path.toStdString()), path);
  QCOMPARE(reference.facts().frames.size(), facts.frames.size());
  for (std::size_t i = 0; i < facts.frames.size(); ++i) {
    QVERIFY2(sameFacts(reference.facts().frames[i], facts.frames[i]),
             qPrintable(QString::number(i)));
  }
  QCOMPARE(reference.extents().max_magnitude, model->extents().max_magnitude);
  QCOMPARE(reference.extents().max_range_m, model->extents().max_range_m);
  QCOMPARE(reference.extents().median_step_s, model->extents().median_step_s);
}

// A long run is measured on several threads: each frame's facts (and the turn rates across the
// threads' seams) are what measuring it alone gives.
void BagTest::longRunMeasuredOnThreadsAsFrameByFrame() {
  const apfm::Run run = unsolvedRun(9001);
  std::vector<double> seen;
  const RunSummary summary = summarizeRun(run, [&seen](double f) { seen.push_back(f); });
  QCOMPARE(summary.facts.frames.size(), run.frames.size());
  QVERIFY(!summary.params_from_run);
  QCOMPARE(summary.params.range_max, 3.5);
  QVERIFY(!seen.empty());
  QVERIFY(std::is_sorted(seen.begin(), seen.end()));
  QCOMPARE(seen.back(), 1.0);

  const std::unique_ptr<apfm::Planner> planner = apfm::makePlanner(summary.params);
  FactsOptions options;
  options.planner = planner.get();
  RunFacts alone;
  alone.rate_per_second = true;
  alone.frames.resize(run.frames.size());
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    refreshFrameFacts(alone, run, i, summary.params, false, options);
  }
  RunExtents extents;
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    QVERIFY2(sameFacts(alone.frames[i], summary.facts.frames[i]), qPrintable(QString::number(i)));
    QVERIFY(summary.facts.frames[i].safe_angle_deg.has_value());
    extents.include(alone.frames[i]);
  }
  QVERIFY(extents.max_magnitude > 0.0);
  QCOMPARE(summary.extents.max_magnitude, extents.max_magnitude);
  QCOMPARE(summary.extents.max_range_m, 3.006);  // the farthest finite reading
  QVERIFY(summary.extents.has_poses && summary.extents.has_scans);
  QVERIFY(std::abs(summary.extents.median_step_s - 0.1) < 1e-9);
}

void BagTest::cancelledMeasuringStops() {
  const apfm::Run run = unsolvedRun(5000);
  std::atomic<bool> cancel{true};
  const RunSummary summary = summarizeRun(run, {}, &cancel);
  // Nothing was solved: the loader throws such a summary away.
  for (const FrameFacts& f : summary.facts.frames) QVERIFY(!f.safe_angle_deg);
}

// A bag compared with the open one (File → Compare) is solved frame by frame as the open one
// is: its fields in the panels, its series over time, its share of the fixed axis.
void BagTest::comparedBagIsSolvedToo() {
  MainWindow window;
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  QVERIFY(loadAndWait(window, dir_.filePath(QStringLiteral("turtle_bag"))));
  QSignalSpy compared(window.loader(), &RunLoader::compared);
  QVERIFY(window.loader()->load(dir_.filePath(QStringLiteral("schema1.db3.zstd")),
                                RunLoader::Mode::Compare));
  QVERIFY(compared.wait(60000));
  RunModel* model = window.model();
  QCOMPARE(model->comparisons().size(), std::size_t{1});
  const ComparedRun& other = model->comparisons().front();
  QVERIFY(other.by_index);  // the same scans
  QCOMPARE(static_cast<int>(other.facts.frames.size()), kScans);
  QVERIFY(other.max_magnitude > 0.0);
  QCOMPARE(other.max_magnitude, model->extents().max_magnitude);
  for (int k : {0, 7}) {
    model->setCurrentIndex(k);
    const ComparedRun& c = model->comparisons().front();
    QCOMPARE(c.matched, k);
    QCOMPARE(c.series.total.size(), kBeams);
    QCOMPARE(c.series.total, model->currentSeries().total);
    QCOMPARE(c.series.safe_angle_deg, model->currentSeries().safe_angle_deg);
    QVERIFY(!c.series.obstacles_from_file);
    QCOMPARE(c.facts.frames[static_cast<std::size_t>(k)].safe_angle_deg,
             model->facts().frames[static_cast<std::size_t>(k)].safe_angle_deg);
  }
  SeriesPanel* series = raisedSeries(window);
  QCOMPARE(series->runSeries(SeriesPanel::SafeAngle, 1)->count(), kScans);
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::BagTest)
#include "bag_test.moc"
