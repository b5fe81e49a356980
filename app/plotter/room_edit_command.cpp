#include "room_edit_command.h"

#include <utility>

#include "room_editor.h"

namespace apfm::plotter {

RoomEditCommand::RoomEditCommand(RoomEditor* editor, apfm::sim::Room before, int selected_before,
                                 apfm::sim::Room after, int selected_after, const QString& text)
    : QUndoCommand(text),
      editor_(editor),
      before_(std::move(before)),
      after_(std::move(after)),
      selected_before_(selected_before),
      selected_after_(selected_after) {}

void RoomEditCommand::undo() { editor_->applyStep(before_, selected_before_); }

void RoomEditCommand::redo() { editor_->applyStep(after_, selected_after_); }

}  // namespace apfm::plotter
