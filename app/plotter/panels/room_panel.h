#pragma once

#include "panels/panel.h"
#include "panels/room_drawing.h"
#include "panels/room_track.h"

class QAction;
class QGraphicsEllipseItem;
class QGraphicsItemGroup;
class QGraphicsLineItem;
class QGraphicsPathItem;
class QGraphicsRectItem;
class QGraphicsScene;
class QGraphicsSimpleTextItem;

namespace apfm::plotter {

class OffThreadPathItem;
class RoomEditTool;
class RoomEditor;
class RoomView;

/// The room and the trajectory (the paper's Fig. 12), to scale with axes in metres and a grid:
/// walls and obstacles of the recording's room, the labelled start and goal, the path so far,
/// heading vectors where the safe direction differs from the goal, the robot, and the current
/// scan's rays and obstacle points. Files without poses show the scan around a robot at the
/// origin. Where the run ended is marked with its status (a collision at the point where the
/// robot touched); every compared run adds its trajectory, its robot at the matched frame and its
/// end, in its colour.
class RoomPanel : public Panel {
  Q_OBJECT

 public:
  explicit RoomPanel(RunModel* model, QWidget* parent = nullptr);

  RoomView* view() const { return view_; }
  /// Lets the user edit a live session's room here (RoomEditTool); while `editor` has a room the
  /// panel draws it instead of the recording's.
  void setEditor(RoomEditor* editor);
  RoomEditTool* editTool() const { return edit_tool_; }
  /// The footprints drawn now, in obstacle order (for tests).
  QList<QPainterPath> drawnShapes() const;
  /// Number of points of the path drawn so far (for tests).
  int pathPointCount() const { return path_points_; }
  /// The point of the room where the run's robot touched an obstacle (collision runs only).
  std::optional<QPointF> contactPoint() const { return contact_; }
  /// The text at the end of the main run's path ("collision"), empty when it says nothing.
  QString endText() const;
  /// The trajectory drawn for compared run `position`, null past the end.
  QGraphicsPathItem* comparedPath(int position) const;
  /// The label at the end of compared run `position`'s path, null past the end.
  QGraphicsSimpleTextItem* comparedEndLabel(int position) const;
  /// The robot's disc in the world (metres), null when no robot is drawn (a frame without pose).
  QRectF robotRect() const;
  /// The bounds of the path drawn so far, and of the current scan's returns (world, metres).
  QRectF pathRect() const;
  QRectF returnsRect() const;
  /// The current scan's fan (world, metres): the area the LiDAR saw, beams with no return left out.
  QPainterPath scanFan() const;
  /// The text over the view that says why something is not drawn (empty when all is).
  QString hintText() const;
  /// Whether the returns of every frame so far are drawn as a faint map (RViz's decay).
  void setReturnsMapShown(bool on);
  bool returnsMapShown() const;
  /// Number of map cells drawn (for tests).
  int returnsMapCells() const { return map_cells_; }

 protected:
  void showFrame() override;
  void showRun() override;
  void showAppended() override;
  void showComparison() override;
  void restyle() override;

 private:
  /// The recording's room, read again (a new run).
  void readRecordedRoom();
  /// The room to draw: the editor's in a live session, else the recording's (or none).
  const apfm::sim::Room* shownRoom() const;
  /// Draws the shown room with its moving obstacles where they are at the current frame's time
  /// (at its start while editing, where the edits apply).
  void drawRoom();
  /// The whole run's path, faint; returns its bounds.
  QRectF rebuildFullPath();
  /// The end marker and status text of the main run (after a new run or a live step).
  void drawEnd();
  /// Where the view fits: the room, the path and, without a room, the returns of the run's scans.
  QRectF homeBounds();
  /// The faint map of the returns of frames 0 .. current (when shown).
  void drawReturnsMap();
  /// The end labels of the runs, each stacked below the earlier ones that end near it (two runs
  /// with the same end would print over each other).
  void stackEndLabels();
  /// The style's font for the room's labels.
  QFont labelFont() const;
  /// The hint of the run (no poses, no room), and of the current frame (no pose yet).
  void updateHint();
  /// The run's hint as the model is now (none, open a file, no poses, no room).
  QString runHint() const;

  /// What a compared run adds to the room.
  struct Other {
    QGraphicsPathItem* path = nullptr;
    QGraphicsEllipseItem* robot = nullptr;
    QGraphicsSimpleTextItem* end = nullptr;
  };

  QGraphicsScene* scene_;
  RoomView* view_;
  RoomDrawing room_;
  QGraphicsRectItem* floor_ = nullptr;
  QList<QGraphicsPathItem*> shapes_;
  QGraphicsPathItem* markers_ = nullptr;
  OffThreadPathItem* full_path_ = nullptr;
  OffThreadPathItem* path_ = nullptr;
  OffThreadPathItem* headings_ = nullptr;
  OffThreadPathItem* rays_ = nullptr;
  OffThreadPathItem* hits_ = nullptr;
  OffThreadPathItem* returns_ = nullptr;
  OffThreadPathItem* map_ = nullptr;
  QAction* map_action_ = nullptr;
  int map_cells_ = 0;
  QGraphicsItemGroup* robot_ = nullptr;
  QGraphicsEllipseItem* robot_body_ = nullptr;
  QGraphicsLineItem* robot_nose_ = nullptr;
  QGraphicsSimpleTextItem* hint_ = nullptr;
  QGraphicsSimpleTextItem* start_label_ = nullptr;
  QGraphicsSimpleTextItem* goal_label_ = nullptr;
  int path_points_ = 0;
  RoomTrack track_;  ///< the path and arrows in chunks, for path_, headings_ and full_path_
  QGraphicsPathItem* end_mark_ = nullptr;
  QGraphicsSimpleTextItem* end_text_ = nullptr;
  std::optional<QPointF> contact_;
  QList<Other> others_;
  std::optional<apfm::sim::Room> recorded_room_;
  QString room_problem_;
  RoomEditor* editor_ = nullptr;
  RoomEditTool* edit_tool_ = nullptr;
};

}  // namespace apfm::plotter
