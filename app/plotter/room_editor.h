#pragma once

#include <Eigen/Core>
#include <QObject>
#include <QString>
#include <optional>

#include "apfm/sim/room.h"

class QUndoStack;

namespace apfm::plotter {

/// The room of a live session as the user edits it: obstacles dragged, added, deleted and
/// resized, the start and the goal dragged, every change one step of an undo stack. World frame,
/// metres. An edit that would leave an invalid room (the start inside an obstacle, the goal
/// outside the walls; apfm::sim::validateRoom) is refused and the room stays as it was, so
/// room() is always a room the simulator accepts.
class RoomEditor : public QObject {
  Q_OBJECT

 public:
  /// What a point of the room drawing is.
  enum class Part { kNone, kObstacle, kResizeHandle, kStart, kGoal };
  struct Hit {
    Part part = Part::kNone;
    int obstacle = -1;  ///< index into room().obstacles() for kObstacle and kResizeHandle
  };

  explicit RoomEditor(QObject* parent = nullptr);

  /// Starts editing `room` (a room just opened): the undo history starts empty.
  void setRoom(const apfm::sim::Room& room);
  /// Nothing to edit any more (the live session stopped).
  void clear();
  bool hasRoom() const { return room_.has_value(); }
  /// The room as edited, with a drag in progress shown where it is now. Only valid when
  /// hasRoom().
  const apfm::sim::Room& room() const { return *room_; }
  QUndoStack* undoStack() const { return stack_; }

  /// The selected obstacle (-1: none).
  int selected() const { return selected_; }
  void select(int obstacle);

  /// What lies at `point_m`: the start or goal marker within `tolerance_m`, the resize handle of
  /// the selected obstacle within `tolerance_m`, or an obstacle within half of it (the last
  /// drawn, i.e. topmost, first). Segments (walls of no thickness) are not picked.
  Hit hitTest(const Eigen::Vector2d& point_m, double tolerance_m) const;
  /// Where the selected obstacle's resize handle is (the cylinder's rightmost point, the box's
  /// corner on its own +x +y side); nothing without a selection.
  std::optional<Eigen::Vector2d> resizeHandle() const;

  /// A drag of `hit` that starts at `point_m`. dragTo() shows the change at once (roomChanged);
  /// finishDrag() makes it one undo step, or refuses it (rejected) and puts the room back;
  /// cancelDrag() puts it back silently. Returns false when there is nothing to drag there.
  bool beginDrag(const Hit& hit, const Eigen::Vector2d& point_m);
  void dragTo(const Eigen::Vector2d& point_m);
  void finishDrag();
  void cancelDrag();
  bool dragging() const { return drag_.has_value(); }

  /// A cylinder of radius 0.15 m / a 0.3 m square box centred at `point_m`, selected.
  void addCylinder(const Eigen::Vector2d& point_m);
  void addBox(const Eigen::Vector2d& point_m);
  /// Removes the selected obstacle.
  void deleteSelected();
  /// Puts the goal point at `point_m` (nothing: no goal, the robot keeps its heading).
  void setGoal(const std::optional<Eigen::Vector2d>& point_m);

  /// Used by the undo commands (push, undo, redo): the room becomes `room` with `selected`
  /// selected, and roomEdited is emitted.
  void applyStep(const apfm::sim::Room& room, int selected);

 signals:
  /// The room changed (an edit, a drag step, undo or redo).
  void roomChanged();
  /// An edit, undo or redo gave the room a new run should use.
  void roomEdited();
  void selectionChanged(int obstacle);
  /// An edit was refused; `reason` says why ("start: inside obstacles[2] (a cylinder)").
  void rejected(const QString& reason);

 private:
  struct Drag {
    Hit hit;
    Eigen::Vector2d from_m;
    apfm::sim::Room before;
  };
  /// Makes `after` the room as one undo step named `text`, or refuses it. `before` is the room
  /// the step undoes to.
  void commit(const apfm::sim::Room& before, const apfm::sim::Room& after, int selected_after,
              const QString& text);
  void restore(const apfm::sim::Room& room, int selected);
  /// The undo step's name for a drag of `part`.
  static QString dragName(Part part);
  /// The room of `drag` moved to `point_m`.
  apfm::sim::Room dragged(const Drag& drag, const Eigen::Vector2d& point_m) const;

  std::optional<apfm::sim::Room> room_;
  int selected_ = -1;
  std::optional<Drag> drag_;
  QUndoStack* stack_;
};

}  // namespace apfm::plotter
