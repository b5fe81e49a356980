#pragma once

#include <QUndoCommand>

#include "apfm/sim/room.h"

namespace apfm::plotter {

class RoomEditor;

/// One edit of the room as an undo step: the whole room before and after (rooms share their
/// immutable shapes, so a snapshot costs a few pointers per obstacle), and the selection with
/// each.
class RoomEditCommand : public QUndoCommand {
 public:
  RoomEditCommand(RoomEditor* editor, apfm::sim::Room before, int selected_before,
                  apfm::sim::Room after, int selected_after, const QString& text);

  void undo() override;
  void redo() override;

 private:
  RoomEditor* editor_;
  apfm::sim::Room before_;
  apfm::sim::Room after_;
  int selected_before_;
  int selected_after_;
};

}  // namespace apfm::plotter
