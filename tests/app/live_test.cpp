#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineSeries>
#include <QMessageBox>
#include <QPushButton>
#include <QScatterSeries>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cmath>
#include <csignal>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/planner.h"
#include "apfm/run_resolver.h"
#include "apfm/sim/journal_reader.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "apfm/sim/room_loader.h"
#include "frame_series.h"
#include "live/changed_frames_strip.h"
#include "live/live_controller.h"
#include "live/live_controls.h"
#include "live/live_session.h"
#include "live/recovery_bar.h"
#include "live/what_if.h"
#include "main_window.h"
#include "panels/forces_panel.h"
#include "panels/parameters_panel.h"
#include "run_loader.h"
#include "run_model.h"
#include "signal_quitter.h"
#include "test_support.h"

namespace apfm::plotter {

namespace {
const QString kPaperRoom = QStringLiteral(APFM_SAMPLES_DIR "/rooms/paper_room.json");

/// Fields, poses, times and safe directions: what a live frame must share with the simulator's.
bool sameFrame(const apfm::Frame& a, const apfm::Frame& b) {
  return a.repulsive == b.repulsive && a.attractive == b.attractive && a.total == b.total &&
         a.pose_world == b.pose_world && a.time_s == b.time_s &&
         a.safe_angle_deg == b.safe_angle_deg;
}
}  // namespace

/// A live session drives the simulator exactly: its frames are the Navigator's own.
class LiveTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    // Journals a failed earlier run of these tests left would be offered here.
    QDir(LiveSession::journalDir()).removeRecursively();
  }
  void tellsRoomsFromForcesFiles();
  void steppingMatchesTheSimulator();
  void journalHoldsTheRunUntilStopped();
  void windowOpensARoomAndRunsToTheEnd();
  void badRoomKeepsTheOldSession();
  void parameterChangeResolvesTheCurrentFrame();
  void parameterChangeAppliesToTheNextSteps();
  void savedRoomAndRecordingReadBack();
  void whatIfOnARecording();
  void journalGoesWhenTheRunEndsIsSavedOrReset();
  void journalOfAKilledRunIsRecovered();
  void recoveryBarCanBeDismissedOrDiscarded();
  void anotherPlottersLiveJournalIsLeftAlone();
  void fileOnTheCommandLineOpensDespiteAJournal();
  // Last: it runs the event loop to its end.
  void sigtermQuitsAndRemovesTheJournal();

 private:
  std::vector<apfm::Frame> leaveKilledJournal(const QString& name, int steps);
};

void LiveTest::tellsRoomsFromForcesFiles() {
  QVERIFY(LiveSession::isRoomFile(kPaperRoom));
  QVERIFY(!LiveSession::isRoomFile(QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json")));
  QVERIFY(LiveSession::isRoomFile(QStringLiteral("whatever.world")));
  QVERIFY(!LiveSession::isRoomFile(QStringLiteral("/no/such/file.json")));
  QVERIFY(!LiveController::sampleRooms().isEmpty());
}

void LiveTest::steppingMatchesTheSimulator() {
  RunModel model;
  LiveSession session(&model);
  apfm::Parameters params;
  session.open(kPaperRoom, params);
  QVERIFY(session.isActive());
  QCOMPARE(model.frameCount(), 0);
  QVERIFY(model.run().meta && !model.run().meta->room.is_null());
  int steps = 0;
  while (session.step()) QVERIFY(++steps < 10000);

  apfm::sim::Navigator reference(apfm::sim::loadRoom(kPaperRoom.toStdString(), params), params);
  const apfm::sim::NavigationStatus status = reference.run();
  QCOMPARE(session.status(), status);
  QCOMPARE(model.frameCount(), static_cast<int>(reference.frames().size()));
  QVERIFY(model.frameCount() > 1);
  for (std::size_t i = 0; i < reference.frames().size(); ++i) {
    QVERIFY2(sameFrame(model.run().frames[i], reference.frames()[i]),
             qPrintable(QStringLiteral("frame %1 differs").arg(i)));
  }
  QCOMPARE(model.currentIndex(), model.frameCount() - 1);
  QVERIFY(!session.step());  // an ended run stays ended
}

void LiveTest::journalHoldsTheRunUntilStopped() {
  RunModel model;
  LiveSession session(&model);
  session.open(kPaperRoom, apfm::Parameters{});
  QVERIFY2(session.journalPath().isEmpty(), "no journal before the first step");
  for (int i = 0; i < 3; ++i) QVERIFY(session.step());
  const QString journal = session.journalPath();
  QVERIFY(!journal.isEmpty());
  const apfm::Run recovered = apfm::sim::readJournal(journal.toStdString());
  QCOMPARE(recovered.frames.size(), std::size_t{3});
  QVERIFY(sameFrame(recovered.frames[2], model.run().frames[2]));
  session.stop();
  QVERIFY(!QFile::exists(journal));
  QVERIFY(!session.isActive());
}

void LiveTest::journalGoesWhenTheRunEndsIsSavedOrReset() {
  QTemporaryDir dir;
  RunModel model;
  LiveSession session(&model);
  session.open(kPaperRoom, apfm::Parameters{});
  QVERIFY(session.step());
  QString journal = session.journalPath();
  QVERIFY(QFile::exists(journal));
  // Reset: a new, empty run has nothing to journal yet.
  session.reset();
  QVERIFY(!QFile::exists(journal));
  QVERIFY(session.journalPath().isEmpty());
  // Saved: the file holds it all; the next step starts a journal of the whole run again.
  QVERIFY(session.step());
  QVERIFY(session.step());
  journal = session.journalPath();
  session.saveRecording(dir.filePath(QStringLiteral("saved.json")));
  QVERIFY(!QFile::exists(journal));
  QVERIFY(session.journalPath().isEmpty());
  QVERIFY(session.step());
  QCOMPARE(apfm::sim::readJournal(session.journalPath().toStdString()).frames.size(),
           std::size_t{3});
  // Ended: the run is whole in the window.
  journal = session.journalPath();
  int steps = 0;
  while (session.step()) QVERIFY(++steps < 10000);
  QVERIFY(!QFile::exists(journal));
  QVERIFY(session.journalPath().isEmpty());
}

void LiveTest::sigtermQuitsAndRemovesTheJournal() {
  auto* window = new MainWindow;
  window->openFile(kPaperRoom);
  LiveSession* session = window->live()->session();
  QVERIFY(session->step());
  const QString journal = session->journalPath();
  QVERIFY(QFile::exists(journal));
  SignalQuitter quitter;
  QTimer::singleShot(0, [] { ::raise(SIGTERM); });
  QCOMPARE(QApplication::exec(), 0);  // quit as a closed window quits, not killed
  QCOMPARE(quitter.received(), SIGTERM);
  delete window;  // what main() does after exec()
  QVERIFY(!QFile::exists(journal));
}

void LiveTest::windowOpensARoomAndRunsToTheEnd() {
  MainWindow window;
  window.openFile(kPaperRoom);
  LiveSession* session = window.live()->session();
  QVERIFY(session->isActive());
  QVERIFY(session->journalPath().isEmpty());
  window.live()->offerRecovery();
  QVERIFY(window.live()->recoveryBar()->isHidden());
  QCOMPARE(window.model()->frameCount(), 0);
  LiveControls* controls = window.live()->controls();
  QVERIFY(controls->stepButton()->isEnabled());
  controls->stepButton()->click();
  QCOMPARE(window.model()->frameCount(), 1);
  session->setRate(0.0);
  controls->runButton()->click();
  QVERIFY(session->isRunning());
  QTRY_VERIFY_WITH_TIMEOUT(!session->isRunning(), 60000);
  QVERIFY(session->status() != apfm::sim::NavigationStatus::kRunning);
  QVERIFY(controls->statusLabel()->text().contains(
      QString::fromStdString(apfm::sim::statusLabel(apfm::sim::statusName(session->status())))));
  QVERIFY(!controls->stepButton()->isEnabled());
  const int frames = window.model()->frameCount();
  controls->resetButton()->click();
  QCOMPARE(window.model()->frameCount(), 0);
  QVERIFY(session->step());
  QVERIFY(frames > 1);
}

void LiveTest::badRoomKeepsTheOldSession() {
  RunModel model;
  LiveSession session(&model);
  session.open(kPaperRoom, apfm::Parameters{});
  QVERIFY(session.step());
  const QString bad = QDir::temp().filePath(QStringLiteral("apfm_live_test_bad_room.json"));
  QFile file(bad);
  QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
  file.write(R"({"obstacles": [{"type": "cylinder", "x": 1, "y": 0, "radious": 1}]})");
  file.close();
  QVERIFY_THROWS_EXCEPTION(apfm::Error, session.open(bad, apfm::Parameters{}));
  QFile::remove(bad);
  QVERIFY(session.isActive());
  QCOMPARE(model.frameCount(), 1);
}

void LiveTest::parameterChangeResolvesTheCurrentFrame() {
  MainWindow window;
  window.openFile(kPaperRoom);
  LiveSession* session = window.live()->session();
  QVERIFY(session->step());
  QVERIFY(session->step());
  const apfm::Frame recorded = *window.model()->currentFrame();
  QVERIFY(recorded.scan);
  QDoubleSpinBox* threshold =
      window.live()->parametersPanel()->spinBox(QStringLiteral("threshold"));
  QVERIFY(threshold);
  threshold->setValue(2.5);
  apfm::Parameters changed;
  changed.threshold = 2.5;
  const apfm::Frame expected =
      apfm::frameFromSolution(*recorded.scan, apfm::makePlanner(changed)->solve(*recorded.scan));
  const apfm::Frame& shown = *window.model()->currentFrame();
  QCOMPARE(window.model()->thresholdM(), 2.5);
  QVERIFY(shown.total == expected.total && shown.repulsive == expected.repulsive &&
          shown.safe_angle_deg == expected.safe_angle_deg);
  QVERIFY(shown.pose_world == recorded.pose_world && shown.time_s == recorded.time_s);
  QVERIFY(!(shown.total == recorded.total));  // a wider threshold sees other obstacles
  QCOMPARE(session->parameters().threshold, 2.5);
}

void LiveTest::parameterChangeAppliesToTheNextSteps() {
  RunModel model;
  LiveSession session(&model);
  apfm::Parameters params;
  session.open(kPaperRoom, params);
  QVERIFY(session.step());
  QVERIFY(session.step());
  const apfm::Pose2D here = *model.run().frames.back().pose_world;
  params.speed = 0.3;
  session.setParameters(params);
  QVERIFY(session.step());
  QVERIFY(session.step());
  const auto& frames = model.run().frames;
  QCOMPARE(frames.size(), std::size_t{4});
  QVERIFY(*frames[3].time_s > *frames[2].time_s && *frames[2].time_s > *frames[1].time_s);
  // The faster robot covers more ground per step than before the change.
  const double before =
      std::hypot(here.x_m - frames[0].pose_world->x_m, here.y_m - frames[0].pose_world->y_m);
  const double after = std::hypot(frames[3].pose_world->x_m - frames[2].pose_world->x_m,
                                  frames[3].pose_world->y_m - frames[2].pose_world->y_m);
  QVERIFY2(after > before * 2.0, qPrintable(QStringLiteral("%1 vs %2").arg(after).arg(before)));
  apfm::Parameters bad = params;
  bad.threshold = -1.0;
  QVERIFY_THROWS_EXCEPTION(apfm::Error, session.setParameters(bad));
  QCOMPARE(session.parameters().speed, 0.3);
}

void LiveTest::savedRoomAndRecordingReadBack() {
  MainWindow window;
  window.openFile(kPaperRoom);
  LiveSession* session = window.live()->session();
  for (int i = 0; i < 5; ++i) QVERIFY(session->step());
  const QString room_path = QDir::temp().filePath(QStringLiteral("apfm_live_test_room.json"));
  const QString run_path = QDir::temp().filePath(QStringLiteral("apfm_live_test_run.json"));
  QVERIFY(window.live()->saveRoom(room_path));
  QVERIFY(window.live()->saveRecording(run_path));
  const apfm::sim::Room room = apfm::sim::readRoomFile(room_path.toStdString());
  QVERIFY(apfm::sim::roomToJson(room) == apfm::sim::roomToJson(session->room()));
  const apfm::Run run = apfm::readForcesFile(run_path.toStdString());
  QCOMPARE(run.frames.size(), std::size_t{5});
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    QVERIFY(sameFrame(run.frames[i], window.model()->run().frames[i]));
  }
  QVERIFY(run.meta && run.meta->parameters == session->parameters());
  QFile::remove(room_path);
  QFile::remove(run_path);
}

void LiveTest::whatIfOnARecording() {
  MainWindow window;
  QVERIFY(loadAndWait(window, QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json")));
  LiveController* live = window.live();
  QVERIFY(!live->session()->isActive());
  QVERIFY(live->whatIf()->hasRecorded());
  const apfm::Run recorded = window.model()->run();
  QVERIFY(recorded.meta && recorded.meta->parameters);
  QCOMPARE(live->parametersPanel()->parameters(), *recorded.meta->parameters);

  // Its own parameters give its own fields back: nothing changes.
  QSignalSpy done(live->whatIf(), &WhatIf::resolvedRun);
  live->applyParameters();
  QVERIFY(done.wait(60000));
  QCOMPARE(done.takeFirst().at(0).toString(), QString());
  QVERIFY(live->whatIf()->resolved());
  const apfm::Run& same = *live->whatIf()->resolved();
  QCOMPARE(same.frames.size(), recorded.frames.size());
  for (std::size_t i = 0; i < same.frames.size(); ++i) {
    QVERIFY(same.frames[i].total == recorded.frames[i].total);
    QVERIFY(same.frames[i].repulsive == recorded.frames[i].repulsive);
  }
  QVERIFY(live->changedFramesStrip()->changedFrames().empty());
  // The re-solve is a compared run of the model: its own lines and marker in the forces panel.
  QVERIFY(window.model()->whatIf());
  QVERIFY(window.forcesPanel()->comparedTotalSeries(0)->isVisible());
  QCOMPARE(window.forcesPanel()->comparedTotalSeries(0)->points(),
           window.forcesPanel()->totalSeries()->points());

  // Other parameters: the recorded frames stay, the changed ones are marked.
  QDoubleSpinBox* threshold = live->parametersPanel()->spinBox(QStringLiteral("threshold"));
  threshold->setValue(3.0);
  QVERIFY(done.wait(60000));
  apfm::Parameters other = *recorded.meta->parameters;
  other.threshold = 3.0;
  const apfm::Run expected = apfm::resolveRun(recorded, other, "test");
  const auto changed = apfm::changedSafeDirections(recorded, expected);
  QVERIFY(!changed.empty());
  QCOMPARE(live->changedFramesStrip()->changedFrames(), changed);
  QVERIFY(window.model()->run().frames[0].total == recorded.frames[0].total);
  const auto current = static_cast<std::size_t>(window.model()->currentIndex());
  QCOMPARE(window.forcesPanel()->comparedTotalSeries(0)->points(),
           fieldPoints(expected.frames[current].total));
  // Its safe direction has its own marker and value, the recording's stays as recorded.
  const auto resolved_safe = apfm::recordedSafeAngleDeg(expected.frames[current], other.goal_deg);
  QVERIFY(resolved_safe);
  QScatterSeries* marker = window.forcesPanel()->comparedSafeMarker(0);
  QCOMPARE(marker->count(), 1);
  QCOMPARE(marker->at(0).x(), *resolved_safe);
  QVERIFY(marker->pointLabelsFormat().contains(QString::number(*resolved_safe, 'f', 1)));
  QCOMPARE(window.forcesPanel()->safeMarkerSeries()->at(0).x(),
           *window.model()->currentSeries().safe_angle_deg);
  QCOMPARE(window.model()->whatIf()->series.safe_angle_deg, resolved_safe);
}

/// What a killed plotter leaves in the journal folder: a journal of `steps` frames nobody owns.
std::vector<apfm::Frame> LiveTest::leaveKilledJournal(const QString& name, int steps) {
  [&] { QVERIFY(QDir().mkpath(LiveSession::journalDir())); }();
  const std::string output = (LiveSession::journalDir() + QLatin1Char('/') + name).toStdString();
  apfm::sim::Navigator navigator(apfm::sim::loadRoom(kPaperRoom.toStdString()), apfm::Parameters{});
  for (int i = 0; i < steps; ++i) navigator.step();
  // A Recorder that never writes: its journal stays when it goes, as a kill leaves it.
  apfm::sim::Recorder recorder(navigator.parameters(), apfm::sim::roomToJson(navigator.room()));
  recorder.openJournal(output);
  for (const apfm::Frame& frame : navigator.frames()) recorder.addFrame(frame);
  return navigator.frames();
}

void LiveTest::journalOfAKilledRunIsRecovered() {
  const std::vector<apfm::Frame> frames = leaveKilledJournal(QStringLiteral("killed.json"), 4);
  const QString journal = LiveSession::journalDir() + QStringLiteral("/killed.json.journal");
  QVERIFY(QFile::exists(journal));

  MainWindow window;
  window.show();
  // A bar in the window, no question before anything else: the window works meanwhile.
  window.live()->offerRecovery();
  QVERIFY(QApplication::activeModalWidget() == nullptr);
  RecoveryBar* bar = window.live()->recoveryBar();
  QVERIFY(!bar->isHidden());
  QVERIFY(bar->label()->text().contains(QStringLiteral("interrupted")));
  QCOMPARE(window.model()->frameCount(), 0);
  bar->recoverButton()->click();
  QVERIFY(bar->isHidden());
  QCOMPARE(window.model()->frameCount(), 4);
  for (std::size_t i = 0; i < 4; ++i) {
    QVERIFY(sameFrame(window.model()->run().frames[i], frames[i]));
  }
  // The journal went only once its frames were saved, and the saved file is what is open.
  QVERIFY(!QFile::exists(journal));
  const QString saved = LiveController::recoveredDir() + QStringLiteral("/killed.json");
  QCOMPARE(apfm::readForcesFile(saved.toStdString()).frames.size(), std::size_t{4});
  QCOMPARE(window.model()->source(), saved);
  QVERIFY(window.live()->whatIf()->hasRecorded());
  QFile::remove(saved);
}

void LiveTest::recoveryBarCanBeDismissedOrDiscarded() {
  leaveKilledJournal(QStringLiteral("dismissed.json"), 2);
  const QString journal = LiveSession::journalDir() + QStringLiteral("/dismissed.json.journal");
  {
    MainWindow window;
    window.show();
    window.live()->offerRecovery();
    QVERIFY(!window.live()->recoveryBar()->isHidden());
    // Offered here: a second plotter does not offer it at the same time.
    MainWindow second;
    second.live()->offerRecovery();
    QVERIFY(second.live()->recoveryBar()->isHidden());
    window.live()->recoveryBar()->dismissButton()->click();
    QVERIFY(window.live()->recoveryBar()->isHidden());
    QVERIFY(QFile::exists(journal));  // kept for the next start
  }
  MainWindow window;
  window.show();
  window.live()->offerRecovery();
  QVERIFY(!window.live()->recoveryBar()->isHidden());
  window.live()->recoveryBar()->discardButton()->click();
  QVERIFY(!QFile::exists(journal));
  QVERIFY(window.live()->recoveryBar()->isHidden());
}

void LiveTest::anotherPlottersLiveJournalIsLeftAlone() {
  // A second plotter's live run: a journal owned (locked) by a live session.
  RunModel model;
  LiveSession other(&model);
  other.open(kPaperRoom, apfm::Parameters{});
  QVERIFY(other.step());
  const QString journal = other.journalPath();
  QVERIFY(QFile::exists(journal));
  MainWindow window;
  window.live()->offerRecovery();
  QVERIFY2(window.live()->recoveryBar()->isHidden(), "a live run is no interrupted run");
  QVERIFY(QFile::exists(journal));
  QVERIFY(other.step());
  QCOMPARE(apfm::sim::readJournal(journal.toStdString()).frames.size(), std::size_t{2});
}

void LiveTest::fileOnTheCommandLineOpensDespiteAJournal() {
  leaveKilledJournal(QStringLiteral("left.json"), 2);
  const QString journal = LiveSession::journalDir() + QStringLiteral("/left.json.journal");
  MainWindow window;
  window.show();
  QSignalSpy loaded(window.loader(), &RunLoader::loaded);
  window.openFile(QStringLiteral(APFM_SAMPLES_DIR "/runs/paper_room.json"));
  window.live()->offerRecovery();  // as main() does once the window is up
  QVERIFY(QApplication::activeModalWidget() == nullptr);
  QTRY_COMPARE_WITH_TIMEOUT(loaded.count(), 1, 60000);
  QVERIFY(window.model()->frameCount() > 0);
  QVERIFY(!window.live()->recoveryBar()->isHidden());
  window.live()->recoveryBar()->discardButton()->click();
  QVERIFY(!QFile::exists(journal));
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::LiveTest)
#include "live_test.moc"
