#include "live_controller.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QToolBar>
#include <QUndoStack>
#include <utility>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"
#include "apfm/method_registry.h"
#include "apfm/sim/claimed_journal.h"
#include "apfm/sim/journal_reader.h"
#include "apfm/sim/navigation_status.h"
#include "apfm/sim/room_file.h"
#include "changed_frames_strip.h"
#include "error_line.h"
#include "live_controls.h"
#include "live_session.h"
#include "model_folders_dialog.h"
#include "panels/parameters_panel.h"
#include "recovery_bar.h"
#include "room_editor.h"
#include "run_loader.h"
#include "run_model.h"
#include "what_if.h"

namespace apfm::plotter {

LiveController::LiveController(QMainWindow* window, RunModel* model, RunLoader* loader)
    : QObject(window),
      window_(window),
      model_(model),
      session_(new LiveSession(model, this)),
      controls_(new LiveControls(session_, window)),
      bar_(new QToolBar(tr("Live simulation"), window)),
      params_panel_(new ParametersPanel(window)),
      params_dock_(new QDockWidget(tr("Parameters"), window)),
      strip_(new ChangedFramesStrip(model, window)),
      what_if_bar_(new QToolBar(tr("What-if changes"), window)),
      what_if_(new WhatIf(model, strip_, this)),
      editor_(new RoomEditor(this)),
      recovery_bar_(new RecoveryBar(window)) {
  // A row of its own above the other bars.
  window_->addToolBar(Qt::TopToolBarArea, recovery_bar_);
  window_->addToolBarBreak(Qt::TopToolBarArea);
  connect(recovery_bar_, &RecoveryBar::recoverClicked, this, &LiveController::recoverClaimed);
  connect(recovery_bar_, &RecoveryBar::discardClicked, this, &LiveController::discardClaimed);
  // Not now: let the journal go for another plotter or the next start.
  connect(recovery_bar_, &RecoveryBar::dismissed, this, [this] { claim_.reset(); });
  what_if_bar_->setObjectName(QStringLiteral("whatIfBar"));
  what_if_bar_->setMovable(false);
  what_if_bar_->addWidget(new QLabel(tr("Safe direction changes:"), what_if_bar_));
  what_if_bar_->addWidget(strip_);
  connect(loader, &RunLoader::loaded, what_if_, &WhatIf::takeRecorded);
  connect(session_, &LiveSession::started, what_if_, &WhatIf::clear);
  connect(what_if_, &WhatIf::resolvedRun, this, [this](const QString& error) {
    showMessage(error.isEmpty() ? tr("Re-solved: the safe direction changes in %n frame(s)",
                                     nullptr, static_cast<int>(strip_->changedFrames().size()))
                                : tr("Re-solve failed: %1").arg(error));
  });
  bar_->setObjectName(QStringLiteral("liveBar"));
  bar_->addWidget(controls_);
  window_->addToolBar(Qt::TopToolBarArea, bar_);
  params_dock_->setObjectName(QStringLiteral("parametersDock"));
  params_dock_->setWidget(params_panel_);
  window_->addDockWidget(Qt::RightDockWidgetArea, params_dock_);
  connect(params_panel_, &ParametersPanel::parametersChanged, this,
          &LiveController::applyParameters);
  connect(session_, &LiveSession::started, this, [this] {
    params_panel_->setParameters(session_->parameters());
    // A new start (Reset included) ends what the last run's "ended" said.
    window_->statusBar()->clearMessage();
  });
  connect(loader, &RunLoader::loaded, this,
          [this] { params_panel_->setParameters(model_->parameters()); });
  // A replayed file replaces the live run in the model, so the session has nothing to drive.
  connect(loader, &RunLoader::loaded, session_, &LiveSession::stop);
  connect(session_, &LiveSession::ended, this, [this](const QString& status) {
    showMessage(tr("Live run ended: %1")
                    .arg(QString::fromStdString(apfm::sim::statusLabel(status.toStdString()))),
                0);
  });
  connect(session_, &LiveSession::warning, this,
          [this](const QString& text) { showMessage(text); });
  connect(session_, &LiveSession::stopped, editor_, &RoomEditor::clear);
  connect(editor_, &RoomEditor::rejected, this, [this](const QString& text) { showMessage(text); });
  connect(editor_, &RoomEditor::roomEdited, this, [this] {
    if (!session_->isActive()) return;
    try {
      session_->setRoom(editor_->room());
      if (session_->hasPendingRoom()) showMessage(tr("Room edited: press Reset to run in it"));
    } catch (const apfm::Error& error) {
      showMessage(tr("Room not applied: %1").arg(QString::fromUtf8(error.what())));
    }
  });
}

LiveController::~LiveController() = default;

void LiveController::addEditActions(QMenu* edit) {
  QAction* undo = editor_->undoStack()->createUndoAction(edit, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = editor_->undoStack()->createRedoAction(edit, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
}

void LiveController::addFileActions(QMenu* file) {
  QMenu* samples = file->addMenu(tr("&New from Sample"));
  samples->setToolTip(tr("Start a live simulation on one of the sample rooms"));
  connect(samples, &QMenu::aboutToShow, this, [this, samples] {
    samples->clear();
    const QStringList rooms = sampleRooms();
    if (rooms.isEmpty()) samples->addAction(tr("(no sample rooms found)"))->setEnabled(false);
    for (const QString& path : rooms) {
      samples->addAction(QFileInfo(path).completeBaseName(), this,
                         [this, path] { openRoom(path); });
    }
    const auto worlds = sampleWorlds();
    if (!worlds.empty()) samples->addSection(tr("Gazebo worlds"));
    for (const apfm::sim::WorldSample& world : worlds) {
      const QString path = QString::fromStdString(world.world_path);
      const apfm::Pose2D start = world.start_world;
      samples->addAction(QString::fromStdString(world.name), this,
                         [this, path, start] { openRoom(path, start); });
    }
  });
  QAction* model_paths = file->addAction(tr("Gazebo &Model Folders…"), this,
                                         [this] { ModelFoldersDialog::edit(window_); });
  model_paths->setToolTip(tr("Where Gazebo worlds' models are looked for first"));
  QAction* save_recording = file->addAction(tr("Save &Recording…"), this, [this] {
    // The extension chooses the format (bag::recordingFormatFor): MCAP opens in Foxglove.
    const QString path =
        askSavePath(tr("Save live run as recording"),
                    {tr("MCAP recordings (*.mcap)"), tr("JSON recordings (*.json)")});
    if (!path.isEmpty()) saveRecording(path);
  });
  save_recording->setToolTip(tr("Write the live run so far as a recording"));
  QAction* save_room = file->addAction(tr("&Save Room…"), this, [this] {
    const QString path = askSavePath(tr("Save room"), {tr("JSON files (*.json)")});
    if (!path.isEmpty()) saveRoom(path);
  });
  save_room->setShortcut(QKeySequence::Save);
  auto enable = [this, save_recording, save_room] {
    save_recording->setEnabled(session_->isActive());
    save_room->setEnabled(session_->isActive());
  };
  connect(session_, &LiveSession::started, this, enable);
  connect(session_, &LiveSession::stopped, this, enable);
  enable();
}

void LiveController::setMethod(const QString& word) {
  apfm::Parameters params = session_->parameters();
  apfm::applyMethodWord(word.toStdString(), params);
  session_->setParameters(params);
  params_panel_->setParameters(params);
}

void LiveController::applyParameters() {
  const apfm::Parameters& params = params_panel_->parameters();
  try {
    params.validate();
    if (!session_->isActive()) {
      what_if_->apply(params);
      return;
    }
    session_->setParameters(params);
    model_->setParameters(params);
    if (const apfm::Frame* frame = model_->currentFrame(); frame && frame->scan) {
      model_->replaceFrame(model_->currentIndex(), LiveSession::resolveFrame(*frame, params));
    }
  } catch (const apfm::Error& error) {
    showMessage(tr("Parameters not applied: %1").arg(QString::fromUtf8(error.what())));
  }
}

bool LiveController::saveRecording(const QString& path) {
  try {
    session_->saveRecording(path);
    showMessage(tr("Saved the live run to %1").arg(QFileInfo(path).fileName()));
    return true;
  } catch (const apfm::Error& error) {
    showError(tr("Cannot save recording"), QString::fromUtf8(error.what()));
    return false;
  }
}

bool LiveController::saveRoom(const QString& path) {
  try {
    if (!session_->isActive()) throw apfm::Error(path.toStdString() + ": no room open");
    const apfm::sim::Room& room = editor_->hasRoom() ? editor_->room() : session_->room();
    apfm::writeFileAtomic(path.toStdString(), apfm::sim::roomToJson(room).dump(2) + "\n");
    showMessage(tr("Saved the room to %1").arg(QFileInfo(path).fileName()));
    return true;
  } catch (const apfm::Error& error) {
    showError(tr("Cannot save room"), QString::fromUtf8(error.what()));
    return false;
  }
}

QString LiveController::askSavePath(const QString& title, const QStringList& filters) {
  QString chosen = filters.value(0);
  QString path = QFileDialog::getSaveFileName(window_, title, QDir::homePath(),
                                              filters.join(QStringLiteral(";;")), &chosen);
  if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty()) {
    // "Name (*.ext)" gives ".ext".
    const qsizetype star = chosen.lastIndexOf(QStringLiteral("*."));
    const qsizetype close = chosen.indexOf(QLatin1Char(')'), star);
    if (star >= 0 && close > star) path += chosen.mid(star + 1, close - star - 1);
  }
  return path;
}

void LiveController::showError(const QString& title, const QString& text) {
  auto* box =
      new QMessageBox(QMessageBox::Warning, title, errorLine(text), QMessageBox::Ok, window_);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void LiveController::openRoom(const QString& path, std::optional<apfm::Pose2D> start_world) {
  try {
    session_->open(path, session_->parameters(), modelPaths(), start_world);
    editor_->setRoom(session_->room());
    showMessage(tr("Live simulation of %1: press Step or Run").arg(QFileInfo(path).fileName()));
  } catch (const apfm::Error& error) {
    const QString message = QString::fromUtf8(error.what());
    if (ModelFoldersDialog::isMissingModel(message)) {
      ModelFoldersDialog::offer(window_, message,
                                [this, path, start_world] { openRoom(path, start_world); });
    } else {
      showError(tr("Cannot open room"), message);
    }
  }
}

void LiveController::offerRecovery() {
  claim_.reset();
  const QDir dir(LiveSession::journalDir());
  // Newest first; a journal another plotter writes (live) or offers (claimed) is not claimable.
  for (const QString& name :
       dir.entryList({QStringLiteral("*.journal")}, QDir::Files, QDir::Time)) {
    auto claim = apfm::sim::ClaimedJournal::claim(dir.filePath(name).toStdString());
    if (!claim) continue;
    const QFileInfo info(dir.filePath(name));
    claim_ = std::move(claim);
    recovery_bar_->offer(tr("A live run was interrupted when the plotter stopped (%1, %2). "
                            "Recover what was journalled?")
                             .arg(info.lastModified().toString(QStringLiteral("yyyy-MM-dd hh:mm")),
                                  QLocale().formattedDataSize(info.size())));
    return;
  }
  recovery_bar_->hide();
}

QString LiveController::recoveredDir() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/recovered");
}

void LiveController::recoverClaimed() {
  if (!claim_) return;
  const QString journal = QString::fromStdString(claim_->path());
  try {
    apfm::Run run = apfm::sim::readJournal(claim_->path());
    // Saved before the journal goes: a recording beside the other recovered runs.
    if (!QDir().mkpath(recoveredDir())) {
      throw apfm::Error(recoveredDir().toStdString() + ": cannot create the folder");
    }
    QString name = QFileInfo(journal).fileName();
    name.chop(static_cast<int>(QStringLiteral(".journal").size()));
    const QString saved = recoveredDir() + QLatin1Char('/') + name;
    apfm::writeForcesFile(saved.toStdString(), run);
    claim_->remove();
    claim_.reset();
    recovery_bar_->hide();
    session_->stop();
    model_->setRun(std::move(run), saved);
    what_if_->takeRecorded();
    params_panel_->setParameters(model_->parameters());
    showMessage(tr("Recovered %n frame(s) to %1", nullptr, model_->frameCount()).arg(saved), 0);
  } catch (const apfm::Error& error) {
    // The journal stays: a later version may read it, or the disk may have room later.
    recovery_bar_->offer(tr("Cannot recover: %1").arg(QString::fromUtf8(error.what())));
    recovery_bar_->recoverButton()->setEnabled(false);  // Discard, or keep it (×)
  }
}

void LiveController::discardClaimed() {
  if (!claim_) return;
  try {
    claim_->remove();
    showMessage(tr("Discarded the interrupted live run"));
  } catch (const apfm::Error& error) {
    showMessage(QString::fromUtf8(error.what()));
  }
  claim_.reset();
  recovery_bar_->hide();
}

void LiveController::shutdown() { session_->stop(); }

QStringList LiveController::sampleRoomDirs() {
  const QString app_dir = QCoreApplication::applicationDirPath();
  QStringList dirs = {
      app_dir + QStringLiteral("/../share/apfm-plotter/samples/rooms"),
  };
  for (const QString& share :
       QStandardPaths::standardLocations(QStandardPaths::GenericDataLocation)) {
    dirs << share + QStringLiteral("/apfm-plotter/samples/rooms");
  }
  dirs << QStringLiteral(APFM_SOURCE_SAMPLES_DIR "/rooms");
  return dirs;
}

QStringList LiveController::sampleRooms() {
  for (const QString& folder : sampleRoomDirs()) {
    const QDir dir(folder);
    const QStringList names = dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    if (names.isEmpty()) continue;
    QStringList paths;
    for (const QString& name : names) paths << QDir::cleanPath(dir.filePath(name));
    return paths;
  }
  return {};
}

std::vector<apfm::sim::WorldSample> LiveController::sampleWorlds() {
  for (const QString& folder : sampleRoomDirs()) {
    const QString list = QDir::cleanPath(folder + QStringLiteral("/../worlds/samples.json"));
    if (!QFileInfo::exists(list)) continue;
    try {
      return apfm::sim::readWorldSamples(list.toStdString());
    } catch (const apfm::Error&) {
      continue;  // a broken list in one place: the next place may have a good one
    }
  }
  return {};
}

namespace {
const QString kModelPathsKey = QStringLiteral("gazebo/model_paths");
}  // namespace

QStringList LiveController::modelPaths() {
  return QSettings().value(kModelPathsKey).toStringList();
}

void LiveController::setModelPaths(const QStringList& folders) {
  QSettings().setValue(kModelPathsKey, folders);
}

void LiveController::showMessage(const QString& text, int timeout_ms) {
  window_->statusBar()->showMessage(errorLine(text), timeout_ms);
}

}  // namespace apfm::plotter
