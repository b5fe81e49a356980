#pragma once

#include <QObject>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "apfm/pose2d.h"
#include "apfm/sim/world_sample.h"

namespace apfm::sim {
class ClaimedJournal;
}  // namespace apfm::sim

class QMainWindow;
class QMenu;
class QToolBar;
class QDockWidget;

namespace apfm::plotter {

class ChangedFramesStrip;
class LiveControls;
class WhatIf;
class ParametersPanel;
class RecoveryBar;
class LiveSession;
class RunLoader;
class RoomEditor;
class RunModel;

/// Puts live simulation into the window: the session, its controls toolbar, the File menu
/// entries (New from sample, Recover live run) and the status bar messages, so that MainWindow
/// only forwards room files here.
class LiveController : public QObject {
  Q_OBJECT

 public:
  /// The what-if's re-solve of a recorded run goes into `model` as a compared run.
  LiveController(QMainWindow* window, RunModel* model, RunLoader* loader);
  ~LiveController() override;

  LiveSession* session() const { return session_; }
  LiveControls* controls() const { return controls_; }
  QToolBar* toolBar() const { return bar_; }
  ParametersPanel* parametersPanel() const { return params_panel_; }
  QDockWidget* parametersDock() const { return params_dock_; }
  /// The strip marking what-if changes, in a toolbar the window puts under the timeline.
  QToolBar* whatIfBar() const { return what_if_bar_; }
  ChangedFramesStrip* changedFramesStrip() const { return strip_; }
  WhatIf* whatIf() const { return what_if_; }
  /// The live room as the user edits it (the room panel's edit tool works on it).
  RoomEditor* roomEditor() const { return editor_; }

  /// Adds "New from sample", "Save recording" and "Save room" to `file`.
  void addFileActions(QMenu* file);
  /// Adds Undo and Redo of room edits to `edit`.
  void addEditActions(QMenu* edit);
  /// Starts a live session on a room file or world (its models looked for in modelPaths()
  /// first; `start_world` replacing its start when given); errors show in a message box.
  void openRoom(const QString& path, std::optional<apfm::Pose2D> start_world = std::nullopt);
  /// Offers, in the recovery bar, the newest journal a killed plotter left behind (one no other
  /// plotter writes or offers); claims it meanwhile. Hides the bar when there is none.
  void offerRecovery();
  /// The bar's Recover: writes the claimed journal as a recording into recoveredDir(), then
  /// removes the journal and opens the recording. On failure the journal stays.
  void recoverClaimed();
  /// The bar's Discard: removes the claimed journal.
  void discardClaimed();
  RecoveryBar* recoveryBar() const { return recovery_bar_; }
  /// Where recovered live runs are saved (QStandardPaths::AppDataLocation/recovered).
  static QString recoveredDir();
  /// The edited parameters. In a live session the current frame is re-solved from its scan at
  /// once and shown in place, and the run goes on with them; on a recorded run with scans the
  /// run is re-solved beside the recording (WhatIf). Bad values show in the status bar.
  void applyParameters();
  /// The method live sessions run (the plotter's --method WORD, a word of the method registry):
  /// the Parameters dock shows it with its own parameters. Throws apfm::Error for an unknown word.
  void setMethod(const QString& word);
  /// Writes the live run as a recording / the room as edited as a room file (atomically);
  /// errors show in a message box. Return whether the file was written.
  bool saveRecording(const QString& path);
  bool saveRoom(const QString& path);
  /// Stops the session before the window closes (its journal goes: the user closed it).
  void shutdown();

  /// The folders looked in for sample rooms: beside the program (build tree and install), the
  /// install share folder, then the source tree the program was built from.
  static QStringList sampleRoomDirs();
  /// The room files of the first sample folder that has any.
  static QStringList sampleRooms();
  /// The Gazebo worlds of the first sample list found (`samples/worlds/samples.json` beside a
  /// sample room folder), with their launch files' spawn poses; empty when there is none.
  static std::vector<apfm::sim::WorldSample> sampleWorlds();
  /// The plotter's setting "Gazebo model folders" (searched first for `model://` URIs, as
  /// `--model-path` on the command line), kept in QSettings.
  static QStringList modelPaths();
  static void setModelPaths(const QStringList& folders);

 private:
  void showMessage(const QString& text, int timeout_ms = 8000);
  void showError(const QString& title, const QString& text);
  /// A path from the save dialog, "" when cancelled. `filters` are the dialog's "Name (*.ext)"
  /// entries; a name typed without an extension gets the chosen filter's.
  QString askSavePath(const QString& title, const QStringList& filters);

  QMainWindow* window_;
  RunModel* model_;
  LiveSession* session_;
  LiveControls* controls_;
  QToolBar* bar_;
  ParametersPanel* params_panel_;
  QDockWidget* params_dock_;
  ChangedFramesStrip* strip_;
  QToolBar* what_if_bar_;
  WhatIf* what_if_;
  RoomEditor* editor_;
  RecoveryBar* recovery_bar_;
  std::unique_ptr<apfm::sim::ClaimedJournal> claim_;  ///< the journal the bar offers
};

}  // namespace apfm::plotter
