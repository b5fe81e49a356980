#pragma once

#include <QImage>
#include <QObject>
#include <QPoint>
#include <QString>

class QAction;
class QGraphicsView;
class QMenu;

namespace apfm::plotter {

/// The context menu of one chart: a chart view of a panel, the room view, a results chart.
/// *Export this chart…* writes the chart alone (no toolbar, no dock, the rest of the window
/// left out) as it is drawn now (zoom, pan, the panel's figure style) to PNG, SVG or PDF through
/// FigureWriter, the exports' one writer; *Copy image* puts it on the clipboard. The menu opens
/// on a right click without a drag (a right drag pans the Series charts) or the menu key, and
/// only when no tool of the view took the click first (the room editor's own menu).
class ChartContextMenu : public QObject {
  Q_OBJECT

 public:
  /// Attaches to `view`, which owns it. Attach before the view's tools that have menus of their
  /// own: they see the events first.
  explicit ChartContextMenu(QGraphicsView* view);

  /// The menu attached to `view`, or null.
  static ChartContextMenu* of(const QGraphicsView* view);

  QGraphicsView* view() const { return view_; }
  QAction* exportAction() const { return export_; }
  QAction* copyAction() const { return copy_; }
  /// What Copy image puts on the clipboard: the chart at twice its logical pixels.
  QImage image() const;
  /// Writes the chart to `path` in the format of its suffix (png, svg, pdf); throws
  /// apfm::Error "<path>: <why>".
  void exportTo(const QString& path) const;
  void copyImage() const;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void chooseExport();
  void showMenu(const QPoint& viewport_pos);
  QString title() const;

  QGraphicsView* view_;
  QObject* viewport_;
  QAction* export_;
  QAction* copy_;
  QPoint press_;
  bool right_down_ = false;  ///< the right button is held (a press seen, no release yet)
  bool pending_ = false;     ///< a mouse context-menu event came while held: open at the release
};

}  // namespace apfm::plotter
