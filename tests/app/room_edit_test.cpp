#include <QAction>
#include <QDir>
#include <QFile>
#include <QGraphicsView>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QToolBar>
#include <QUndoStack>
#include <cmath>

#include "apfm/forces_file.h"
#include "apfm/sim/box.h"
#include "apfm/sim/cylinder.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/room_file.h"
#include "live/live_controller.h"
#include "live/live_controls.h"
#include "live/live_session.h"
#include "main_window.h"
#include "panels/room_edit_tool.h"
#include "panels/room_panel.h"
#include "panels/room_view.h"
#include "room_editor.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {
const QString kPaperRoom = QStringLiteral(APFM_SAMPLES_DIR "/rooms/paper_room.json");
const QString kDynamicRoom = QStringLiteral(APFM_SAMPLES_DIR "/rooms/dynamic_crossing.json");
// The paper room's cylinder at (0.693, 0.403), just left of the robot's first metres.
constexpr int kNearCylinder = 12;

nlohmann::json jsonOf(const apfm::sim::Room& room) { return apfm::sim::roomToJson(room); }

const apfm::sim::Cylinder& cylinderOf(const apfm::sim::Room& room, int index) {
  return static_cast<const apfm::sim::Cylinder&>(
      *room.obstacles()[static_cast<std::size_t>(index)]);
}

bool sameFrame(const apfm::Frame& a, const apfm::Frame& b) {
  return a.repulsive == b.repulsive && a.total == b.total && a.pose_world == b.pose_world &&
         a.time_s == b.time_s && a.safe_angle_deg == b.safe_angle_deg;
}
}  // namespace

/// Editing a live room: the editor's steps and checks, the mouse on the room view, and a reset
/// that runs the edited room exactly as the simulator does.
class RoomEditTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
  void editsAreUndoSteps();
  void invalidEditsAreRefused();
  void mouseDragsAndResizesInTheWindow();
  void editedRoomRunsOnResetAndSaves();
  void movingObstaclesAreDrawnWhereTheyAre();
};

void RoomEditTest::editsAreUndoSteps() {
  RoomEditor editor;
  editor.setRoom(apfm::sim::readRoomFile(kPaperRoom.toStdString()));
  const nlohmann::json original = jsonOf(editor.room());
  const std::size_t count = editor.room().obstacles().size();
  QSignalSpy edited(&editor, &RoomEditor::roomEdited);

  editor.addCylinder({2.0, -1.0});
  QCOMPARE(editor.room().obstacles().size(), count + 1);
  QCOMPARE(editor.selected(), static_cast<int>(count));
  QCOMPARE(cylinderOf(editor.room(), editor.selected()).radiusM(), 0.15);

  // The handle of a cylinder is its rightmost point: dragging it sets the radius.
  const auto handle = editor.resizeHandle();
  QVERIFY(handle && handle->isApprox(Eigen::Vector2d(2.15, -1.0)));
  QVERIFY(editor.beginDrag(editor.hitTest(*handle, 0.01), *handle));
  editor.dragTo({2.0, -0.6});
  editor.finishDrag();
  QCOMPARE(cylinderOf(editor.room(), editor.selected()).radiusM(), 0.4);

  editor.addBox({-1.0, -3.5});
  const auto& box = static_cast<const apfm::sim::Box&>(*editor.room().obstacles().back());
  QCOMPARE(box.widthM(), 0.3);
  // Moving keeps size and yaw; the press point may be anywhere on the box.
  QVERIFY(editor.beginDrag(editor.hitTest({-0.95, -3.45}, 0.01), {-0.95, -3.45}));
  editor.dragTo({-0.45, -3.25});
  editor.finishDrag();
  const auto& moved = static_cast<const apfm::sim::Box&>(*editor.room().obstacles().back());
  QVERIFY(moved.center().isApprox(Eigen::Vector2d(-0.5, -3.3)));
  QCOMPARE(moved.heightM(), 0.3);

  editor.setGoal(Eigen::Vector2d(3.0, 3.0));
  QVERIFY(editor.beginDrag(editor.hitTest({3.02, 3.0}, 0.05), {3.02, 3.0}));
  editor.dragTo({3.52, 2.0});
  editor.finishDrag();
  QVERIFY(editor.room().goal()->isApprox(Eigen::Vector2d(3.5, 2.0)));

  editor.select(kNearCylinder);
  editor.deleteSelected();
  QCOMPARE(editor.room().obstacles().size(), count + 1);
  QCOMPARE(editor.selected(), -1);
  QCOMPARE(edited.count(), 7);
  QCOMPARE(editor.undoStack()->count(), 7);
  QCOMPARE(editor.undoStack()->undoText(), QStringLiteral("Delete obstacle"));

  while (editor.undoStack()->canUndo()) editor.undoStack()->undo();
  QVERIFY(jsonOf(editor.room()) == original);
  for (int i = 0; i < 7; ++i) editor.undoStack()->redo();
  QCOMPARE(editor.room().obstacles().size(), count + 1);
  QVERIFY(editor.room().goal()->isApprox(Eigen::Vector2d(3.5, 2.0)));

  // A press and release without a move is no step; a press on nothing starts no drag.
  QVERIFY(editor.beginDrag(editor.hitTest({3.5, 2.0}, 0.05), {3.5, 2.0}));
  editor.finishDrag();
  QCOMPARE(editor.undoStack()->count(), 7);
  QVERIFY(!editor.beginDrag(editor.hitTest({0.0, -2.5}, 0.01), {0.0, -2.5}));
}

void RoomEditTest::invalidEditsAreRefused() {
  RoomEditor editor;
  editor.setRoom(apfm::sim::readRoomFile(kPaperRoom.toStdString()));
  const nlohmann::json original = jsonOf(editor.room());
  QSignalSpy rejected(&editor, &RoomEditor::rejected);

  // The near cylinder dragged over the robot's start (the origin).
  const Eigen::Vector2d centre = cylinderOf(editor.room(), kNearCylinder).center();
  QVERIFY(editor.beginDrag(editor.hitTest(centre, 0.01), centre));
  editor.dragTo({0.0, 0.0});
  QVERIFY(jsonOf(editor.room()) != original);  // the drag shows while it lasts
  editor.finishDrag();
  QCOMPARE(rejected.count(), 1);
  QVERIFY2(rejected.front().front().toString().contains(QStringLiteral("start")),
           qPrintable(rejected.front().front().toString()));
  QVERIFY(jsonOf(editor.room()) == original);
  QCOMPARE(editor.undoStack()->count(), 0);

  editor.addCylinder({0.05, 0.0});  // on the start
  // The start dragged into the cylinder.
  QVERIFY(editor.beginDrag(editor.hitTest({0.0, 0.0}, 0.05), {0.0, 0.0}));
  QCOMPARE(editor.hitTest({0.0, 0.0}, 0.05).part, RoomEditor::Part::kStart);
  editor.dragTo(centre);
  editor.finishDrag();
  QCOMPARE(rejected.count(), 3);
  QVERIFY(jsonOf(editor.room()) == original);

  editor.clear();
  QVERIFY(!editor.hasRoom());
  editor.addBox({1.0, 1.0});  // nothing to edit: nothing happens
  QVERIFY(!editor.hasRoom());
}

void RoomEditTest::mouseDragsAndResizesInTheWindow() {
  MainWindow window;
  window.resize(1400, 900);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  window.openFile(kPaperRoom);
  RoomEditor* editor = window.live()->roomEditor();
  QVERIFY(editor->hasRoom());
  RoomPanel* panel = window.roomPanel();
  RoomView* view = panel->view();
  QVERIFY(panel->editTool());
  QVERIFY(panel->editTool()->editAction()->isEnabled());
  panel->editTool()->setEditing(true);
  QVERIFY(panel->editTool()->editing());

  QWidget* viewport = view->viewport();
  const double metres_per_px = 1.0 / std::hypot(view->transform().m11(), view->transform().m12());
  const Eigen::Vector2d centre = cylinderOf(editor->room(), kNearCylinder).center();
  const auto at = [view](const Eigen::Vector2d& p) { return view->mapFromScene(p.x(), p.y()); };
  const Eigen::Vector2d target = centre + Eigen::Vector2d(0.6, -0.3);
  QTest::mousePress(viewport, Qt::LeftButton, {}, at(centre));
  QCOMPARE(editor->selected(), kNearCylinder);
  QTest::mouseMove(viewport, at(centre + Eigen::Vector2d(0.3, -0.1)));
  QTest::mouseMove(viewport, at(target));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, at(target));
  const Eigen::Vector2d now = cylinderOf(editor->room(), kNearCylinder).center();
  QVERIFY2((now - target).norm() < 3 * metres_per_px,
           qPrintable(QStringLiteral("dragged to %1, %2").arg(now.x()).arg(now.y())));
  QCOMPARE(editor->undoStack()->count(), 1);
  // The panel draws the edited room.
  QVERIFY(panel->drawnShapes()[kNearCylinder].boundingRect().contains(QPointF(now.x(), now.y())));

  // The square handle resizes.
  const Eigen::Vector2d handle = *editor->resizeHandle();
  const Eigen::Vector2d wider = now + Eigen::Vector2d(0.5, 0.0);
  QTest::mousePress(viewport, Qt::LeftButton, {}, at(handle));
  QTest::mouseMove(viewport, at(wider));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, at(wider));
  QVERIFY(std::abs(cylinderOf(editor->room(), kNearCylinder).radiusM() - 0.5) < 3 * metres_per_px);
  // APFM_SCREENSHOT_DIR=dir keeps a picture of the window while editing (for the README).
  if (const QString dir = qEnvironmentVariable("APFM_SCREENSHOT_DIR"); !dir.isEmpty()) {
    QCoreApplication::processEvents();  // lays out the toolbar's new actions
    QVERIFY(window.grab().save(QDir(dir).filePath(QStringLiteral("plotter_room_editing.png"))));
  }

  // The toolbar adds and deletes; Undo in the Edit menu takes every step back.
  view->centerOn(2.0, -2.5);  // new obstacles go in the middle of the view: not on the start
  const int before = static_cast<int>(editor->room().obstacles().size());
  for (QAction* action : panel->toolBar()->actions()) {
    if (action->text() == QStringLiteral("+ Box")) action->trigger();
  }
  QCOMPARE(static_cast<int>(editor->room().obstacles().size()), before + 1);
  for (QAction* action : panel->toolBar()->actions()) {
    if (action->text() == QStringLiteral("Delete")) action->trigger();
  }
  QCOMPARE(static_cast<int>(editor->room().obstacles().size()), before);
  while (editor->undoStack()->canUndo()) editor->undoStack()->undo();
  QVERIFY(cylinderOf(editor->room(), kNearCylinder).center() == centre);

  // With editing off the mouse pans again and edits nothing.
  panel->editTool()->setEditing(false);
  QTest::mousePress(viewport, Qt::LeftButton, {}, at(centre));
  QTest::mouseMove(viewport, at(target));
  QTest::mouseRelease(viewport, Qt::LeftButton, {}, at(target));
  QVERIFY(cylinderOf(editor->room(), kNearCylinder).center() == centre);
}

void RoomEditTest::editedRoomRunsOnResetAndSaves() {
  MainWindow window;
  window.openFile(kPaperRoom);
  LiveSession* session = window.live()->session();
  RoomEditor* editor = window.live()->roomEditor();
  const nlohmann::json original = jsonOf(session->room());

  // Before the first step an edit applies at once.
  editor->addCylinder({3.0, 0.6});
  QVERIFY(!session->hasPendingRoom());
  QVERIFY(jsonOf(session->room()) == jsonOf(editor->room()));
  editor->undoStack()->undo();
  QVERIFY(jsonOf(session->room()) == original);

  apfm::sim::Navigator unedited(apfm::sim::roomFromJson(original, apfm::JsonPath("x")),
                                session->parameters());
  unedited.run();
  QVERIFY(unedited.frames().size() > 12);

  // After some steps it waits for Reset: the run so far keeps the room it ran in.
  for (int i = 0; i < 5; ++i) QVERIFY(session->step());
  const apfm::Frame fifth = window.model()->run().frames.back();
  QVERIFY(sameFrame(unedited.frames()[4], fifth));
  const apfm::Pose2D later = *unedited.frames()[12].pose_world;
  editor->addCylinder({later.x_m, later.y_m});  // into the robot's way
  QVERIFY(session->hasPendingRoom());
  QVERIFY(jsonOf(session->room()) == original);
  QCOMPARE(window.model()->frameCount(), 5);
  window.live()->controls()->resetButton()->click();
  QCOMPARE(window.model()->frameCount(), 0);
  QVERIFY(!session->hasPendingRoom());
  const nlohmann::json edited = jsonOf(editor->room());
  QVERIFY(jsonOf(session->room()) == edited);
  QVERIFY(window.model()->run().meta->room == edited);
  while (session->step()) {
  }

  apfm::sim::Navigator reference(editor->room(), session->parameters());
  QCOMPARE(session->status(), reference.run());
  QCOMPARE(window.model()->frameCount(), static_cast<int>(reference.frames().size()));
  for (std::size_t i = 0; i < reference.frames().size(); ++i) {
    QVERIFY2(sameFrame(window.model()->run().frames[i], reference.frames()[i]),
             qPrintable(QStringLiteral("frame %1 differs").arg(i)));
  }
  QVERIFY(unedited.frames().back().pose_world != reference.frames().back().pose_world);

  const QString room_path = QDir::temp().filePath(QStringLiteral("apfm_room_edit_test.json"));
  const QString run_path = QDir::temp().filePath(QStringLiteral("apfm_room_edit_run.json"));
  QVERIFY(window.live()->saveRoom(room_path));
  QVERIFY(jsonOf(apfm::sim::readRoomFile(room_path.toStdString())) == edited);
  QVERIFY(window.live()->saveRecording(run_path));
  const apfm::Run saved = apfm::readForcesFile(run_path.toStdString());
  QVERIFY(saved.meta->room == edited);
  QCOMPARE(saved.frames.size(), reference.frames().size());
  for (std::size_t i = 0; i < saved.frames.size(); ++i) {
    QVERIFY(sameFrame(saved.frames[i], reference.frames()[i]));
  }

  // The saved room opens again as the room it was.
  window.openFile(room_path);
  QVERIFY(jsonOf(window.live()->roomEditor()->room()) == edited);
  QCOMPARE(window.live()->roomEditor()->undoStack()->count(), 0);
  QFile::remove(room_path);
  QFile::remove(run_path);
}

void RoomEditTest::movingObstaclesAreDrawnWhereTheyAre() {
  MainWindow window;
  window.openFile(kDynamicRoom);
  LiveSession* session = window.live()->session();
  QVERIFY(session->room().hasMovingObstacles());
  for (int i = 0; i < 12; ++i) QVERIFY(session->step());
  RoomPanel* panel = window.roomPanel();
  const apfm::Frame& frame = window.model()->run().frames.back();
  const apfm::sim::Room then = session->room().at(*frame.time_s);
  const auto check = [&](const apfm::sim::Room& room) {
    const QList<QPainterPath> drawn = panel->drawnShapes();
    QCOMPARE(drawn.size(), static_cast<qsizetype>(room.obstacles().size()));
    for (std::size_t i = 0; i < room.obstacles().size(); ++i) {
      const Eigen::Vector2d c = room.obstacles()[i]->boundingCircle().center_m;
      const QPointF d = drawn[static_cast<qsizetype>(i)].boundingRect().center();
      QVERIFY2(std::abs(d.x() - c.x()) < 1e-9 && std::abs(d.y() - c.y()) < 1e-9,
               qPrintable(QStringLiteral("obstacle %1").arg(i)));
    }
  };
  check(then);
  QVERIFY(jsonOf(then) != jsonOf(session->room()));
  // Scrubbing back draws them where they were then; editing shows the start of the run.
  window.model()->setCurrentIndex(0);
  check(session->room().at(*window.model()->run().frames.front().time_s));
  window.model()->setCurrentIndex(11);
  panel->editTool()->setEditing(true);
  check(session->room());
}

}  // namespace apfm::plotter

QTEST_MAIN(apfm::plotter::RoomEditTest)
#include "room_edit_test.moc"
