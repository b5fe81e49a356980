#pragma once

#include <QList>
#include <QString>
#include <Qt>
#include <functional>
class QWidget;

namespace apfm::plotter {

class Panel;
class RunModel;

/// One kind of panel: everything the window, the View menu, the saved layout and the export's
/// `--panels` need to know of it, so that a new panel is its own file and one row of
/// panelTable().
struct PanelSpec {
  QString name;   ///< `--panels` name; the dock is "<name>Dock" in saved layouts
  QString title;  ///< the dock's title
  Qt::DockWidgetArea area;
  std::function<Panel*(RunModel* model, QWidget* parent)> make;
  bool exportable;  ///< drawn by `--export` (and the report)
  /// The panel whose dock this one shares as a tab in the default layout, that one in front
  /// (empty: a dock of its own in `area`).
  QString tab_with = {};
};

/// Every panel, in the order of the View menu and of the docks in each area.
const QList<PanelSpec>& panelTable();
/// The names of the exportable panels, in table order.
QStringList exportablePanelNames();

}  // namespace apfm::plotter
