#include "panels/panel_table.h"

#include <QCoreApplication>
#include <QStringList>

#include "panels/forces_panel.h"
#include "panels/frame_details_panel.h"
#include "panels/room_panel.h"
#include "panels/scan_panel.h"
#include "panels/series_panel.h"

namespace apfm::plotter {

namespace {

template <typename P>
std::function<Panel*(RunModel*, QWidget*)> factory() {
  return [](RunModel* model, QWidget* parent) -> Panel* { return new P(model, parent); };
}

QString tr(const char* text) { return QCoreApplication::translate("PanelTable", text); }

}  // namespace

const QList<PanelSpec>& panelTable() {
  static const QList<PanelSpec> table{
      {QStringLiteral("scan"), tr("LiDAR scan"), Qt::LeftDockWidgetArea, factory<ScanPanel>(),
       true},
      {QStringLiteral("forces"), tr("Forces"), Qt::LeftDockWidgetArea, factory<ForcesPanel>(),
       true},
      {QStringLiteral("room"), tr("Room and trajectory"), Qt::RightDockWidgetArea,
       factory<RoomPanel>(), true},
      {QStringLiteral("details"), tr("Frame details"), Qt::RightDockWidgetArea,
       factory<FrameDetailsPanel>(), false},
      // A tab beside the forces: stacked under them, three charts of a hundred pixels at
      // 1600 x 900 had no room left for their tick labels.
      {QStringLiteral("series"), tr("Series"), Qt::LeftDockWidgetArea, factory<SeriesPanel>(), true,
       QStringLiteral("forces")},
  };
  return table;
}

QStringList exportablePanelNames() {
  QStringList names;
  for (const PanelSpec& spec : panelTable()) {
    if (spec.exportable) names.append(spec.name);
  }
  return names;
}

}  // namespace apfm::plotter
