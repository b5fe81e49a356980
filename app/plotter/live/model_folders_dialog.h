#pragma once

#include <QString>
#include <functional>

class QWidget;

namespace apfm::plotter {

/// The Gazebo model folders (LiveController::modelPaths(), kept in QSettings): File → Gazebo
/// Model Folders… edits them, and a world that fails to open for a model not found offers the
/// same editor and opens the world again once a folder is added.
class ModelFoldersDialog {
 public:
  /// Asks for the folders, one a line; returns whether the list changed (and was saved).
  static bool edit(QWidget* parent);
  /// Whether `message` (a world's error) says that a model or mesh was not found.
  static bool isMissingModel(const QString& message);
  /// The error dialog of a world whose model was not found: `message` with a *Gazebo Model
  /// Folders…* button; when the folders are changed there, `reopen` is called. Returns at once
  /// (the box is open()ed); the box is `parent`'s child.
  static void offer(QWidget* parent, const QString& message, const std::function<void()>& reopen);
  /// The text of the box's button.
  static QString buttonText();
};

}  // namespace apfm::plotter
