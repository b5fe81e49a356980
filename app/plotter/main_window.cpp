#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "apfm/json_file.h"
#include "figure_style_dialog.h"
#include "live/live_controller.h"
#include "live/live_session.h"
#include "panels/forces_panel.h"
#include "panels/frame_details_panel.h"
#include "panels/room_panel.h"
#include "panels/scan_panel.h"
#include "recent_files.h"
#include "results/results_window.h"
#include "run_loader.h"
#include "run_model.h"
#include "timeline_widget.h"

namespace {
// Bump when the set or names of docks change, so an old saved layout is not half-applied.
constexpr int kLayoutVersion = 1;
}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      model_(new RunModel(this)),
      loader_(new RunLoader(model_, this, this)),
      scan_(new ScanPanel(model_, this)),
      forces_(new ForcesPanel(model_, this)),
      room_(new RoomPanel(model_, this)),
      details_(new FrameDetailsPanel(model_, this)),
      timeline_(new TimelineWidget(model_, this)),
      live_(new LiveController(this, model_, loader_, forces_)),
      file_label_(new QLabel(this)),
      frame_label_(new QLabel(this)),
      safe_label_(new QLabel(this)) {
  Q_INIT_RESOURCE(apfm_plotter);
  setWindowTitle(tr("APFM Plotter"));
  setWindowIcon(QIcon(QStringLiteral(":/apfm/apfm-plotter.svg")));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                 QMainWindow::AllowTabbedDocks);
  // Every view is a dock; the (empty) central widget is hidden so the docks share the window.
  auto* central = new QWidget(this);
  setCentralWidget(central);
  central->hide();

  room_->setEditor(live_->roomEditor());
  addPanelDock(scan_, QStringLiteral("scanDock"), Qt::LeftDockWidgetArea);
  addPanelDock(forces_, QStringLiteral("forcesDock"), Qt::LeftDockWidgetArea);
  addPanelDock(room_, QStringLiteral("roomDock"), Qt::RightDockWidgetArea);
  addPanelDock(details_, QStringLiteral("detailsDock"), Qt::RightDockWidgetArea);
  arrangeDefaultLayout();

  auto* timeline_bar = new QToolBar(tr("Timeline"), this);
  timeline_bar->setObjectName(QStringLiteral("timelineBar"));
  timeline_bar->setMovable(false);
  timeline_bar->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, timeline_bar);
  addToolBarBreak(Qt::BottomToolBarArea);
  addToolBar(Qt::BottomToolBarArea, live_->whatIfBar());

  file_label_->setToolTip(tr("The open file"));
  frame_label_->setToolTip(tr("Current frame (frames count from 0)"));
  safe_label_->setToolTip(tr("Safe direction of the current frame, robot frame"));
  statusBar()->addWidget(file_label_, 1);
  statusBar()->addPermanentWidget(frame_label_);
  statusBar()->addPermanentWidget(safe_label_);

  buildMenus();
  connect(model_, &RunModel::frameChanged, this, &MainWindow::updateStatus);
  connect(model_, &RunModel::framesAppended, this, &MainWindow::updateStatus);
  connect(model_, &RunModel::runChanged, this, &MainWindow::updateTitle);
  connect(loader_, &RunLoader::loaded, this, [this](const QString& path) {
    recent_->add(path);
    const auto& warnings = model_->run().warnings;
    statusBar()->showMessage(
        warnings.empty()
            ? tr("Opened %1").arg(QFileInfo(path).fileName())
            : tr("Opened with warnings: %1").arg(QString::fromStdString(warnings.front())),
        8000);
  });
  connect(loader_, &RunLoader::failed, this, &MainWindow::showLoadError);
  connect(loader_, &RunLoader::cancelled, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Cancelled opening %1").arg(QFileInfo(path).fileName()), 5000);
  });

  restoreSettings();
  updateTitle();
  updateStatus();
}

QList<Panel*> MainWindow::panels() const { return {scan_, forces_, room_, details_}; }

QDockWidget* MainWindow::addPanelDock(Panel* panel, const QString& object_name,
                                      Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(panel->title(), this);
  dock->setObjectName(object_name);
  dock->setWidget(panel);
  dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                    QDockWidget::DockWidgetFloatable);
  addDockWidget(area, dock);
  docks_.append(dock);
  return dock;
}

void MainWindow::arrangeDefaultLayout() {
  for (QDockWidget* dock : docks_) {
    dock->setFloating(false);
    dock->show();
  }
  addDockWidget(Qt::LeftDockWidgetArea, docks_[0]);
  splitDockWidget(docks_[0], docks_[1], Qt::Vertical);
  addDockWidget(Qt::RightDockWidgetArea, docks_[2]);
  splitDockWidget(docks_[2], docks_[3], Qt::Vertical);
  tabifyDockWidget(docks_[3], live_->parametersDock());
  docks_[3]->raise();
  resizeDocks({docks_[0], docks_[2]}, {60, 40}, Qt::Horizontal);
  resizeDocks({docks_[2], docks_[3]}, {58, 42}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open…"),
                                  this, &MainWindow::chooseFile);
  open->setShortcut(QKeySequence::Open);
  open->setToolTip(tr("Open a forces file, a recording, or a room or world to simulate"));
  recent_ = new RecentFiles(file->addMenu(tr("Open &Recent")), this);
  live_->addFileActions(file);
  connect(recent_, &RecentFiles::openRequested, this, &MainWindow::openFile);
  file->addSeparator();
  QAction* style = file->addAction(tr("Figure &Style…"), this, [this] {
    auto* dialog = new FigureStyleDialog(style_, this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::accepted, this, [this, dialog] { setFigureStyle(dialog->style()); });
    dialog->open();
  });
  style->setToolTip(
      tr("Fonts, lines, markers, palette, legend, axis ranges and grid of the plots"));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);

  live_->addEditActions(menuBar()->addMenu(tr("&Edit")));

  view_menu_ = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : docks_) view_menu_->addAction(dock->toggleViewAction());
  view_menu_->addAction(live_->parametersDock()->toggleViewAction());
  view_menu_->addAction(tr("Reset &layout"), this, &MainWindow::arrangeDefaultLayout);
  view_menu_->addSeparator();
  QAction* polar = view_menu_->addAction(tr("&Polar scan"));
  polar->setCheckable(true);
  polar->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
  connect(polar, &QAction::toggled, scan_, &ScanPanel::setPolar);
  connect(view_menu_, &QMenu::aboutToShow, polar,
          [this, polar] { polar->setChecked(scan_->isPolar()); });
  QMenu* theme = view_menu_->addMenu(tr("&Theme"));
  auto* themes = new QActionGroup(this);
  for (const QString& name : {QStringLiteral("light"), QStringLiteral("dark")}) {
    QAction* action = theme->addAction(name == QLatin1String("light") ? tr("&Light") : tr("&Dark"));
    action->setCheckable(true);
    action->setData(name);
    themes->addAction(action);
    connect(action, &QAction::triggered, this, [this, name] { setTheme(Theme::byName(name)); });
  }
  connect(theme, &QMenu::aboutToShow, this, [this, themes] {
    for (QAction* action : themes->actions()) {
      action->setChecked(action->data().toString() == theme_.name());
    }
  });

  QMenu* playback = menuBar()->addMenu(tr("&Playback"));
  playback->addActions(timeline_->playbackActions());

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About APFM Plotter"), this, [this] {
    QMessageBox::about(this, tr("About APFM Plotter"),
                       tr("<h3>APFM Plotter %1</h3><p>Replays runs of the Laplace artificial "
                          "potential field method: LiDAR scans, the repulsive, attractive and "
                          "total fields, and the robot's path.</p><p>Opens recordings of this "
                          "project and the JSON files of the paper's ROS&nbsp;2 node.</p>")
                           .arg(QStringLiteral(APFM_VERSION)));
  });
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::setTheme(const Theme& theme) {
  theme_ = theme;
  theme_.applyToApplication();
  for (Panel* panel : panels()) panel->setTheme(theme_);
}

void MainWindow::setFigureStyle(const FigureStyle& style) {
  style_ = style;
  for (Panel* panel : panels()) panel->setFigureStyle(style_);
}

void MainWindow::chooseFile() {
  QSettings settings;
  const QString folder = settings.value(QStringLiteral("lastFolder"), QDir::homePath()).toString();
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open forces file, recording, room, world or evaluation results"), folder,
      tr("Runs, rooms and worlds (*.json *.sdf *.world);;Evaluation results (*.csv);;All files "
         "(*)"));
  if (path.isEmpty()) return;
  settings.setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
  openFile(path);
}

void MainWindow::openFile(const QString& path) {
  if (path.endsWith(QStringLiteral(".csv"), Qt::CaseInsensitive)) {
    openResults(path);
    return;
  }
  if (LiveSession::isRoomFile(path)) {
    recent_->add(path);
    live_->openRoom(path);
    return;
  }
  if (!loader_->load(path)) {
    statusBar()->showMessage(tr("Still opening the previous file"), 4000);
    return;
  }
  statusBar()->showMessage(tr("Opening %1…").arg(QFileInfo(path).fileName()));
}

void MainWindow::openResults(const QString& path) {
  try {
    auto* window = new apfm::plotter::ResultsWindow(path, this);
    window->setWindowFlag(Qt::Window);
    window->setAttribute(Qt::WA_DeleteOnClose);
    connect(window, &apfm::plotter::ResultsWindow::openRequested, this, &MainWindow::openFile);
    window->show();
    recent_->add(path);
  } catch (const std::exception& e) {
    showLoadError(path, QString::fromStdString(e.what()));
  }
}

void MainWindow::showLoadError(const QString& path, const QString& message) {
  statusBar()->showMessage(tr("Could not open %1").arg(QFileInfo(path).fileName()), 8000);
  // open() rather than exec(): the window keeps running (and a test can read and close it).
  auto* box =
      new QMessageBox(QMessageBox::Warning, tr("Cannot open file"), message, QMessageBox::Ok, this);
  box->setInformativeText(model_->isEmpty() ? QString() : tr("The file that was open stays open."));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::updateTitle() {
  const QString source = model_->source();
  setWindowFilePath(source);
  setWindowTitle(source.isEmpty() ? tr("APFM Plotter")
                                  : tr("%1 — APFM Plotter").arg(QFileInfo(source).fileName()));
  file_label_->setText(source.isEmpty() ? tr("No file open — File → Open or drop a file here")
                                        : QDir::toNativeSeparators(source));
}

void MainWindow::updateStatus() {
  if (model_->isEmpty()) {
    frame_label_->setText(QString());
    safe_label_->setText(QString());
    return;
  }
  frame_label_->setText(
      tr("Frame %1 / %2").arg(model_->currentIndex()).arg(model_->frameCount() - 1));
  const auto& safe = model_->currentSeries().safe_angle_deg;
  safe_label_->setText(safe ? tr("Safe direction %1°").arg(*safe, 0, 'f', 1) : QString());
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls() && event->mimeData()->urls().value(0).isLocalFile()) {
    event->acceptProposedAction();
  }
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QString path = event->mimeData()->urls().value(0).toLocalFile();
  if (path.isEmpty()) return;
  event->acceptProposedAction();
  openFile(path);
}

void MainWindow::restoreSettings() {
  QSettings settings;
  setTheme(Theme::byName(settings.value(QStringLiteral("theme")).toString()));
  const QString style = settings.value(QStringLiteral("figureStyle")).toString();
  if (!style.isEmpty()) {
    try {
      setFigureStyle(FigureStyle::fromJson(apfm::parseJsonText(style.toStdString(), "settings"),
                                           "settings", FigureStyle{}));
    } catch (const std::exception&) {
      // A style saved by another version that no longer reads: the screen style stays.
    }
  }
  if (!restoreGeometry(settings.value(QStringLiteral("geometry")).toByteArray())) {
    resize(1600, 900);
  }
  restoreState(settings.value(QStringLiteral("windowState")).toByteArray(), kLayoutVersion);
  timeline_->setSpeed(settings.value(QStringLiteral("playbackSpeed"), 1.0).toDouble());
  timeline_->setLoops(settings.value(QStringLiteral("loop"), false).toBool());
  scan_->setPolar(settings.value(QStringLiteral("polarScan"), false).toBool());
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue(QStringLiteral("geometry"), saveGeometry());
  settings.setValue(QStringLiteral("windowState"), saveState(kLayoutVersion));
  settings.setValue(QStringLiteral("theme"), theme_.name());
  settings.setValue(QStringLiteral("figureStyle"), QString::fromStdString(style_.toJson().dump()));
  settings.setValue(QStringLiteral("playbackSpeed"), timeline_->speed());
  settings.setValue(QStringLiteral("loop"), timeline_->loops());
  settings.setValue(QStringLiteral("polarScan"), scan_->isPolar());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  loader_->cancel();
  live_->shutdown();
  event->accept();
}
