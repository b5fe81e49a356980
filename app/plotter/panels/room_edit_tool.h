#pragma once

#include <QObject>
#include <QPointF>
#include <QPointer>
#include <QWidget>

#include "room_editor.h"

class QAction;
class QGraphicsPathItem;
class QGraphicsRectItem;
class QToolBar;

namespace apfm::plotter {

class RoomView;
struct Theme;

/// Room editing by mouse on a RoomView, for a live session's RoomEditor. With "Edit room" on: a
/// press on an obstacle selects it and drags it, the square handle of the selected one resizes
/// it, the start and goal markers drag, a press elsewhere pans as usual; the context menu adds a
/// cylinder or a box, puts or removes the goal, deletes an obstacle; Delete removes the
/// selection. Every change goes through the editor (undo, checks).
class RoomEditTool : public QObject {
  Q_OBJECT

 public:
  RoomEditTool(RoomView* view, QToolBar* bar, RoomEditor* editor);

  bool editing() const;
  void setEditing(bool on);
  QAction* editAction() const { return edit_; }
  /// Redraws the selection outline and handle (after the room or the theme changed).
  void refresh(const Theme& theme);

 signals:
  void editingChanged(bool on);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  Eigen::Vector2d worldAt(const QPointF& viewport_pos) const;
  /// Eight pixels in metres at the current zoom: how near a marker a press must be.
  double toleranceM() const;
  void showContextMenu(const QPoint& viewport_pos);
  void updateActions();

  RoomView* view_;
  QWidget* viewport_;
  // The editor belongs to the live controller, which may go before the view does.
  QPointer<RoomEditor> editor_;
  QAction* edit_;
  QAction* add_cylinder_;
  QAction* add_box_;
  QAction* delete_;
  QGraphicsPathItem* selection_;
  QGraphicsRectItem* handle_;
};

}  // namespace apfm::plotter
