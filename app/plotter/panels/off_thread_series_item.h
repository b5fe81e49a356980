#pragma once

#include <QGraphicsObject>
#include <QList>

#include "panels/off_thread_painter.h"

class QAbstractSeries;
class QChart;
class QValueAxis;

namespace apfm::plotter {

/// Draws a chart's heaviest line and area series in Qt Charts' place: on screen rasterized off
/// the GUI thread (OffThreadPainter), in a vector figure as paths. A noisy scan is hundreds of
/// full-height spikes over obstacle spans as wide as the plot; a 2048-beam scan and its three
/// fields are thousands of points. Left in the chart, each replaced series costs Qt Charts a
/// stroke of the whole line (the outline it hit-tests the mouse against), and its drawing
/// a thousand thread-pool hand-offs of Qt's raster engine, at every frame switch.
///
/// So the series stay out of the chart: they keep their data (panels replace them whole, tests and
/// exports read them), names, pens and visibility, and this item draws them from their points
/// with the axes they were attached to (linear value axes). The chart's legend and mouse
/// read-out still list them (drawnSeries()). The item lies over the plot area just below Qt
/// Charts' own series (the threshold, the safe direction and the markers stay on top, as before).
class OffThreadSeriesItem : public QGraphicsObject {
  Q_OBJECT

 public:
  explicit OffThreadSeriesItem(QChart* chart);

  /// Draws `series` (a QLineSeries or a QAreaSeries that is in no chart) against `x_axis` and
  /// `y_axis` (value axes of the chart), above the series added before. The item owns it.
  void add(QAbstractSeries* series, QValueAxis* x_axis, QValueAxis* y_axis);
  /// Stops drawing `series` (added before) and deletes it.
  void remove(QAbstractSeries* series);

  /// The series drawn by `chart`'s item (none when it has no item), in the order they were added.
  static QList<QAbstractSeries*> drawnSeries(const QChart* chart);
  /// The series a legend or read-out of `chart` lists: drawnSeries(), then the chart's own.
  static QList<QAbstractSeries*> listedSeries(const QChart* chart);

  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  struct Drawn {
    QAbstractSeries* series = nullptr;
    QValueAxis* x_axis = nullptr;
    QValueAxis* y_axis = nullptr;
  };

  QChart* chart_;
  QList<Drawn> drawn_;
  // Its lines are drawn again at each paint: the image is the thread's shared one.
  OffThreadPainter painter_{OffThreadPainter::Buffer::Shared};
};

}  // namespace apfm::plotter
