#include "panels/room_edit_tool.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QToolBar>
#include <cmath>

#include "panels/room_drawing.h"
#include "panels/room_view.h"
#include "theme.h"

namespace apfm::plotter {

namespace {
constexpr double kPickPixels = 8.0;
constexpr double kHandlePixels = 9.0;
}  // namespace

RoomEditTool::RoomEditTool(RoomView* view, QToolBar* bar, RoomEditor* editor)
    : QObject(view), view_(view), viewport_(view->viewport()), editor_(editor) {
  bar->addSeparator();
  edit_ = bar->addAction(tr("Edit room"));
  edit_->setCheckable(true);
  edit_->setToolTip(
      tr("Drag obstacles, the start and the goal; the square handle resizes; right click adds, "
         "deletes or places the goal. Reset runs the edited room."));
  add_cylinder_ = bar->addAction(tr("+ Cylinder"));
  add_cylinder_->setToolTip(tr("Add a cylinder in the middle of the view"));
  add_box_ = bar->addAction(tr("+ Box"));
  add_box_->setToolTip(tr("Add a box in the middle of the view"));
  delete_ = bar->addAction(tr("Delete"));
  delete_->setShortcut(QKeySequence::Delete);
  delete_->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  view_->addAction(delete_);
  const auto middle = [this] { return worldAt(QPointF(view_->viewport()->rect().center())); };
  connect(edit_, &QAction::toggled, this, [this](bool on) {
    if (!on) editor_->cancelDrag();
    updateActions();
    emit editingChanged(on);
  });
  connect(add_cylinder_, &QAction::triggered, this,
          [this, middle] { editor_->addCylinder(middle()); });
  connect(add_box_, &QAction::triggered, this, [this, middle] { editor_->addBox(middle()); });
  connect(delete_, &QAction::triggered, editor_, &RoomEditor::deleteSelected);
  connect(editor_, &RoomEditor::selectionChanged, this, &RoomEditTool::updateActions);
  connect(editor_, &RoomEditor::roomChanged, this, [this] {
    if (!editor_->hasRoom() && edit_->isChecked()) edit_->setChecked(false);
    updateActions();
  });

  selection_ = view_->scene()->addPath(QPainterPath());
  selection_->setZValue(8);
  handle_ = view_->scene()->addRect(
      QRectF(-kHandlePixels / 2, -kHandlePixels / 2, kHandlePixels, kHandlePixels));
  handle_->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  handle_->setZValue(9);
  viewport_->installEventFilter(this);
  updateActions();
}

bool RoomEditTool::editing() const { return edit_->isChecked() && editor_ && editor_->hasRoom(); }

void RoomEditTool::setEditing(bool on) { edit_->setChecked(on); }

void RoomEditTool::updateActions() {
  const bool can = editor_->hasRoom();
  edit_->setEnabled(can);
  add_cylinder_->setEnabled(editing());
  add_box_->setEnabled(editing());
  delete_->setEnabled(editing() && editor_->selected() >= 0);
  add_cylinder_->setVisible(can);
  add_box_->setVisible(can);
  delete_->setVisible(can);
}

void RoomEditTool::refresh(const Theme& theme) {
  const bool show = editing() && editor_->selected() >= 0;
  selection_->setVisible(show);
  handle_->setVisible(show && editor_->resizeHandle().has_value());
  if (!show) return;
  QPen pen(theme.safe, 2.0, Qt::DashLine);
  pen.setCosmetic(true);
  selection_->setPen(pen);
  selection_->setBrush(Qt::NoBrush);
  selection_->setPath(
      shapePath(*editor_->room().obstacles()[static_cast<std::size_t>(editor_->selected())]));
  if (const auto at = editor_->resizeHandle()) {
    handle_->setPos(at->x(), at->y());
    QPen handle_pen(theme.safe, 1.5);
    handle_pen.setCosmetic(true);
    handle_->setPen(handle_pen);
    handle_->setBrush(theme.plot_background);
  }
}

Eigen::Vector2d RoomEditTool::worldAt(const QPointF& viewport_pos) const {
  const QPointF p = view_->mapToScene(viewport_pos.toPoint());
  return {p.x(), p.y()};
}

double RoomEditTool::toleranceM() const {
  const double scale = std::hypot(view_->transform().m11(), view_->transform().m12());
  return scale > 0.0 ? kPickPixels / scale : 0.05;
}

bool RoomEditTool::eventFilter(QObject* watched, QEvent* event) {
  // Only input events are looked at: others also come while the view is being destroyed.
  const QEvent::Type type = event->type();
  const bool input = type == QEvent::MouseButtonPress || type == QEvent::MouseMove ||
                     type == QEvent::MouseButtonRelease || type == QEvent::MouseButtonDblClick ||
                     type == QEvent::ContextMenu;
  if (!input || watched != viewport_ || !editor_ || !editing()) {
    return QObject::eventFilter(watched, event);
  }
  switch (type) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) break;
      const Eigen::Vector2d at = worldAt(mouse->position());
      const RoomEditor::Hit hit = editor_->hitTest(at, toleranceM());
      if (!editor_->beginDrag(hit, at)) {
        editor_->select(-1);
        break;  // the view pans
      }
      view_->setDragMode(QGraphicsView::NoDrag);
      return true;
    }
    case QEvent::MouseMove:
      if (!editor_->dragging()) break;
      editor_->dragTo(worldAt(static_cast<QMouseEvent*>(event)->position()));
      return true;
    case QEvent::MouseButtonRelease:
      if (!editor_->dragging()) break;
      editor_->dragTo(worldAt(static_cast<QMouseEvent*>(event)->position()));
      editor_->finishDrag();
      view_->setDragMode(QGraphicsView::ScrollHandDrag);
      return true;
    case QEvent::MouseButtonDblClick:
      return true;  // a double click in edit mode must not refit the view under the user
    case QEvent::ContextMenu:
      showContextMenu(static_cast<QContextMenuEvent*>(event)->pos());
      return true;
    default:
      break;
  }
  return QObject::eventFilter(watched, event);
}

void RoomEditTool::showContextMenu(const QPoint& viewport_pos) {
  const Eigen::Vector2d at = worldAt(QPointF(viewport_pos));
  const RoomEditor::Hit hit = editor_->hitTest(at, toleranceM());
  QMenu menu(view_);
  menu.addAction(tr("Add cylinder here"), editor_, [this, at] { editor_->addCylinder(at); });
  menu.addAction(tr("Add box here"), editor_, [this, at] { editor_->addBox(at); });
  menu.addAction(tr("Put the goal here"), editor_, [this, at] { editor_->setGoal(at); });
  if (editor_->room().goal()) {
    menu.addAction(tr("Remove the goal"), editor_, [this] { editor_->setGoal(std::nullopt); });
  }
  if (hit.part == RoomEditor::Part::kObstacle) {
    menu.addSeparator();
    menu.addAction(tr("Delete this obstacle"), editor_, [this, hit] {
      editor_->select(hit.obstacle);
      editor_->deleteSelected();
    });
  }
  menu.exec(view_->viewport()->mapToGlobal(viewport_pos));
}

}  // namespace apfm::plotter
