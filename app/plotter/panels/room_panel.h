#pragma once

#include "panels/panel.h"
#include "panels/room_drawing.h"

class QGraphicsEllipseItem;
class QGraphicsItemGroup;
class QGraphicsLineItem;
class QGraphicsPathItem;
class QGraphicsRectItem;
class QGraphicsScene;
class QGraphicsSimpleTextItem;
class RoomView;

/// The room and the trajectory (the paper's Fig. 12): walls and obstacles of the recording's
/// room, the path so far, heading vectors where the safe direction differs from the goal, the
/// robot, and the current scan's rays and obstacle points. Files without poses show the scan
/// around a robot at the origin.
class RoomPanel : public Panel {
  Q_OBJECT

 public:
  explicit RoomPanel(RunModel* model, QWidget* parent = nullptr);

  RoomView* view() const { return view_; }
  /// Number of points of the path drawn so far (for tests).
  int pathPointCount() const { return path_points_; }

 protected:
  void showFrame() override;
  void showRun() override;
  void showAppended() override;
  void restyle() override;

 private:
  void rebuildRoom();
  /// The whole run's path, faint; returns its bounds.
  QRectF rebuildFullPath();

  QGraphicsScene* scene_;
  RoomView* view_;
  RoomDrawing room_;
  QGraphicsRectItem* floor_ = nullptr;
  QList<QGraphicsPathItem*> shapes_;
  QGraphicsPathItem* markers_ = nullptr;
  QGraphicsPathItem* full_path_ = nullptr;
  QGraphicsPathItem* path_ = nullptr;
  QGraphicsPathItem* headings_ = nullptr;
  QGraphicsPathItem* rays_ = nullptr;
  QGraphicsPathItem* hits_ = nullptr;
  QGraphicsItemGroup* robot_ = nullptr;
  QGraphicsEllipseItem* robot_body_ = nullptr;
  QGraphicsLineItem* robot_nose_ = nullptr;
  QGraphicsSimpleTextItem* hint_ = nullptr;
  int path_points_ = 0;
};
