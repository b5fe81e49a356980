#pragma once

#include <QMainWindow>
#include <QMap>
#include <QString>
#include <QStringList>

#include "figure_style.h"
#include "theme.h"

class QDockWidget;
class QMenu;

namespace apfm::plotter {

class ForcesPanel;
class LiveController;
class FrameDetailsPanel;
class Panel;
class RecentFiles;
class RobotController;
class RoomPanel;
class RunLoader;
class RunModel;
class ScanPanel;
class SeriesPanel;
class TimelineWidget;

/// The plotter's window. It only wires things together: the model, the loader, the panels in
/// docks (one per row of panelTable()), the timeline, menus, settings and the status bar; each
/// of those does its own work.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);

  /// The version of the docks' record (saveState) in the settings and in layout files. Bump
  /// when the set, names or default places of the docks change, so an old saved layout is
  /// neither half-applied nor kept where the default moved on (3: Series a tab beside Forces).
  static constexpr int kDockStateVersion = 3;

  /// Starts loading `path` off the GUI thread; errors show in a message box, the open run stays.
  void openFile(const QString& path);
  /// Opens `paths[0]` and adds the others to the comparison as each finishes loading.
  void openFiles(const QStringList& paths);
  /// Loads `path` off the GUI thread into the comparison with the open run.
  void addToComparison(const QString& path);
  void setTheme(const Theme& theme);
  const Theme& theme() const { return theme_; }
  /// The figure style of every panel (File → Figure Style, kept in the settings).
  void setFigureStyle(const FigureStyle& style);
  const FigureStyle& figureStyle() const { return style_; }

  RunModel* model() const { return model_; }
  RunLoader* loader() const { return loader_; }
  TimelineWidget* timeline() const { return timeline_; }
  ScanPanel* scanPanel() const;
  ForcesPanel* forcesPanel() const;
  RoomPanel* roomPanel() const;
  FrameDetailsPanel* detailsPanel() const;
  SeriesPanel* seriesPanel() const;
  LiveController* live() const { return live_; }
  /// A running robot's connection and its view (File → Connect to Robot…).
  RobotController* robot() const { return robot_; }
  /// The panel of panelTable() row `name`, or null.
  Panel* panel(const QString& name) const { return panels_.value(name); }
  QList<Panel*> panels() const { return panels_.values(); }

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void buildMenus();
  void arrangeDefaultLayout();
  void chooseFile();
  void chooseComparison();
  void showLoadError(const QString& path, const QString& message);
  /// A results.csv of `apfm evaluate` opens in its own window.
  void openResults(const QString& path);
  void updateTitle();
  void restoreSettings();
  void saveSettings() const;

  Theme theme_ = Theme::light();
  FigureStyle style_ = FigureStyle::screen();
  RunModel* model_;
  RunLoader* loader_;
  QMap<QString, Panel*> panels_;
  TimelineWidget* timeline_;
  LiveController* live_;
  RobotController* robot_;
  QList<QDockWidget*> docks_;
  QMenu* view_menu_ = nullptr;
  RecentFiles* recent_ = nullptr;
};

}  // namespace apfm::plotter
