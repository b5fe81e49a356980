#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

#include "apfm/json_file.h"
#include "error_line.h"
#include "figure_style_dialog.h"
#include "live/live_controller.h"
#include "live/live_session.h"
#include "live/robot_controller.h"
#include "panels/forces_panel.h"
#include "panels/frame_details_panel.h"
#include "panels/panel_table.h"
#include "panels/room_panel.h"
#include "panels/scan_panel.h"
#include "panels/series_panel.h"
#include "recent_files.h"
#include "results/results_window.h"
#include "run_loader.h"
#include "run_model.h"
#include "run_status_labels.h"
#include "shortcuts_dialog.h"
#include "timeline_widget.h"
#include "window_layout.h"

// Q_INIT_RESOURCE declares a function of the global namespace: it cannot be used inside ours.
static void initPlotterResources() { Q_INIT_RESOURCE(apfm_plotter); }

namespace apfm::plotter {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      model_(new RunModel(this)),
      loader_(new RunLoader(model_, this, this)),
      timeline_(new TimelineWidget(model_, this)),
      live_(new LiveController(this, model_, loader_)),
      robot_(new RobotController(this, model_, loader_, live_)) {
  initPlotterResources();
  setWindowTitle(tr("APFM Plotter"));
  setWindowIcon(QIcon(QStringLiteral(":/apfm/apfm-plotter.svg")));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  // The bottom docks (the series) sit under the left ones; the right column runs down.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks |
                 QMainWindow::AllowTabbedDocks);
  // Every view is a dock; the (empty) central widget is hidden so the docks share the window.
  auto* central = new QWidget(this);
  setCentralWidget(central);
  central->hide();

  for (const PanelSpec& spec : panelTable()) {
    Panel* panel = spec.make(model_, this);
    panels_.insert(spec.name, panel);
    auto* dock = new QDockWidget(spec.title, this);
    dock->setObjectName(spec.name + QStringLiteral("Dock"));
    dock->setWidget(panel);
    dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                      QDockWidget::DockWidgetFloatable);
    addDockWidget(spec.area, dock);
    docks_.append(dock);
  }
  roomPanel()->setEditor(live_->roomEditor());
  resize(1600, 900);  // before the layout: its proportions are shares of the window's size
  arrangeDefaultLayout();

  auto* timeline_bar = new QToolBar(tr("Timeline"), this);
  timeline_bar->setObjectName(QStringLiteral("timelineBar"));
  timeline_bar->setMovable(false);
  timeline_bar->addWidget(timeline_);
  addToolBar(Qt::BottomToolBarArea, timeline_bar);
  addToolBarBreak(Qt::BottomToolBarArea);
  addToolBar(Qt::BottomToolBarArea, live_->whatIfBar());
  addToolBar(Qt::BottomToolBarArea, robot_->toolBar());
  // A robot followed: the Series panel over its last minutes.
  connect(robot_, &RobotController::seriesSpanChanged, this, [this](double seconds) {
    if (SeriesPanel* series = seriesPanel()) series->setRecentSpanS(seconds);
  });

  new RunStatusLabels(model_, statusBar());

  buildMenus();
  connect(model_, &RunModel::runChanged, this, &MainWindow::updateTitle);
  connect(model_, &RunModel::comparisonChanged, this, &MainWindow::updateTitle);
  connect(loader_, &RunLoader::loaded, this, [this](const QString& path) {
    recent_->add(path);
    const auto& warnings = model_->run().warnings;
    statusBar()->showMessage(
        warnings.empty()
            ? tr("Opened %1").arg(QFileInfo(path).fileName())
            : errorLine(
                  tr("Opened with warnings: %1").arg(QString::fromStdString(warnings.front()))),
        8000);
  });
  connect(loader_, &RunLoader::compared, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Added %1 to the comparison").arg(QFileInfo(path).fileName()),
                             8000);
  });
  connect(loader_, &RunLoader::failed, this, &MainWindow::showLoadError);
  connect(loader_, &RunLoader::cancelled, this, [this](const QString& path) {
    statusBar()->showMessage(tr("Cancelled opening %1").arg(QFileInfo(path).fileName()), 5000);
  });

  restoreSettings();
  updateTitle();
}

ScanPanel* MainWindow::scanPanel() const { return qobject_cast<ScanPanel*>(panel("scan")); }
ForcesPanel* MainWindow::forcesPanel() const { return qobject_cast<ForcesPanel*>(panel("forces")); }
RoomPanel* MainWindow::roomPanel() const { return qobject_cast<RoomPanel*>(panel("room")); }
FrameDetailsPanel* MainWindow::detailsPanel() const {
  return qobject_cast<FrameDetailsPanel*>(panel("details"));
}
SeriesPanel* MainWindow::seriesPanel() const { return qobject_cast<SeriesPanel*>(panel("series")); }

void MainWindow::arrangeDefaultLayout() {
  // The docks of one area are stacked in table order (side by side at the bottom); the
  // parameters share a tab with the last dock on the right.
  QMap<Qt::DockWidgetArea, QDockWidget*> last;
  QList<QDockWidget*> in_front;
  for (qsizetype i = 0; i < docks_.size(); ++i) {
    QDockWidget* dock = docks_[i];
    const PanelSpec& spec = panelTable()[i];
    const Qt::DockWidgetArea area = spec.area;
    dock->setFloating(false);
    dock->show();
    if (!spec.tab_with.isEmpty()) {
      QDockWidget* host = findChild<QDockWidget*>(spec.tab_with + QStringLiteral("Dock"));
      tabifyDockWidget(host, dock);
      in_front.append(host);
    } else if (QDockWidget* before = last.value(area)) {
      splitDockWidget(before, dock,
                      area == Qt::BottomDockWidgetArea ? Qt::Horizontal : Qt::Vertical);
    } else {
      addDockWidget(area, dock);
    }
    last.insert(area, dock);
  }
  if (QDockWidget* right = last.value(Qt::RightDockWidgetArea)) {
    tabifyDockWidget(right, live_->parametersDock());
    in_front.append(right);
  }
  for (QDockWidget* dock : in_front) dock->raise();
  resizeDocks({docks_[0], docks_[2]}, {60, 40}, Qt::Horizontal);
  resizeDocks({docks_[0], docks_[1], docks_[2], docks_[3]}, {50, 50, 58, 42}, Qt::Vertical);
  if (QDockWidget* bottom = last.value(Qt::BottomDockWidgetArea)) {
    resizeDocks({bottom}, {240}, Qt::Vertical);
  }
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(QIcon::fromTheme(QStringLiteral("document-open")), tr("&Open…"),
                                  this, &MainWindow::chooseFile);
  open->setShortcut(QKeySequence::Open);
  open->setToolTip(
      tr("Open a forces file, a recording, a ROS 2 bag, or a room or world to simulate"));
  recent_ = new RecentFiles(file->addMenu(tr("Open &Recent")), this);
  QAction* compare =
      file->addAction(tr("&Add to Comparison…"), this, &MainWindow::chooseComparison);
  compare->setToolTip(tr("Show another run (or the same scans re-solved) beside the open one"));
  live_->addFileActions(file);
  file->addSeparator();
  robot_->addFileActions(file);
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
  view_menu_->addAction(tr("&Save Layout…"), this, [this] { WindowLayout::chooseAndSave(*this); });
  view_menu_->addAction(tr("L&oad Layout…"), this, [this] { WindowLayout::chooseAndLoad(*this); });
  view_menu_->addSeparator();
  QAction* polar = view_menu_->addAction(tr("&Polar scan"));
  polar->setCheckable(true);
  polar->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
  connect(polar, &QAction::toggled, scanPanel(), &ScanPanel::setPolar);
  connect(view_menu_, &QMenu::aboutToShow, polar,
          [this, polar] { polar->setChecked(scanPanel()->isPolar()); });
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
  help->addAction(tr("&Keyboard Shortcuts"), this, [this] {
    auto* dialog = new ShortcutsDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
  });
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
      this, tr("Open forces file, recording, ROS 2 bag, room, world or evaluation results"), folder,
      tr("Runs, bags, rooms and worlds (*.json *.mcap *.db3 *.zstd metadata.yaml *.sdf *.world);;"
         "ROS 2 bags (*.mcap *.db3 *.zstd metadata.yaml);;Evaluation results (*.csv);;All files "
         "(*)"));
  if (path.isEmpty()) return;
  settings.setValue(QStringLiteral("lastFolder"), QFileInfo(path).absolutePath());
  openFile(path);
}

void MainWindow::chooseComparison() {
  if (model_->isEmpty()) {
    statusBar()->showMessage(tr("Open a run first; then add others to compare with it"), 6000);
    return;
  }
  QSettings settings;
  const QString folder = settings.value(QStringLiteral("lastFolder"), QDir::homePath()).toString();
  const QString path = QFileDialog::getOpenFileName(this, tr("Add a run to the comparison"), folder,
                                                    tr("Runs (*.json);;All files (*)"));
  if (!path.isEmpty()) addToComparison(path);
}

void MainWindow::addToComparison(const QString& path) {
  if (!loader_->load(path, RunLoader::Mode::Compare)) {
    statusBar()->showMessage(tr("Still opening the previous file"), 4000);
  }
}

void MainWindow::openFiles(const QStringList& paths) {
  if (paths.isEmpty()) return;
  openFile(paths.front());
  if (paths.size() > 1) loader_->queueComparisons(paths.mid(1));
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
  statusBar()->showMessage(errorLine(tr("Could not open %1").arg(QFileInfo(path).fileName())),
                           8000);
  // open() rather than exec(): the window keeps running (and a test can read and close it).
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Cannot open file"), errorLine(message),
                              QMessageBox::Ok, this);
  box->setInformativeText(model_->isEmpty() ? QString() : tr("The file that was open stays open."));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::updateTitle() {
  const QString source = model_->source();
  setWindowFilePath(source);
  QStringList names;
  for (int run = 0; run < model_->runCount(); ++run) names.append(model_->runName(run));
  setWindowTitle(source.isEmpty() ? tr("APFM Plotter")
                                  : tr("%1 — APFM Plotter").arg(names.join(tr(" vs "))));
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
  restoreGeometry(settings.value(QStringLiteral("geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("windowState")).toByteArray(), kDockStateVersion);
  timeline_->setSpeed(settings.value(QStringLiteral("playbackSpeed"), 1.0).toDouble());
  timeline_->setLoops(settings.value(QStringLiteral("loop"), false).toBool());
  scanPanel()->setPolar(settings.value(QStringLiteral("polarScan"), false).toBool());
}

void MainWindow::saveSettings() const {
  QSettings settings;
  settings.setValue(QStringLiteral("geometry"), saveGeometry());
  settings.setValue(QStringLiteral("windowState"), saveState(kDockStateVersion));
  settings.setValue(QStringLiteral("theme"), theme_.name());
  settings.setValue(QStringLiteral("figureStyle"), QString::fromStdString(style_.toJson().dump()));
  settings.setValue(QStringLiteral("playbackSpeed"), timeline_->speed());
  settings.setValue(QStringLiteral("loop"), timeline_->loops());
  settings.setValue(QStringLiteral("polarScan"), scanPanel()->isPolar());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  loader_->cancel();
  live_->shutdown();
  robot_->shutdown();
  event->accept();
}

}  // namespace apfm::plotter
