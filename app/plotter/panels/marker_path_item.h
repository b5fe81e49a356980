#pragma once

#include <QColor>
#include <QGraphicsItem>
#include <QList>

#include "panels/marker_images.h"

class QChart;
class QScatterSeries;

namespace apfm::plotter {

/// The markers of a chart's scatter series as vector paths, one path per series, for a vector
/// figure (SVG, PDF): Qt Charts' light markers, cheap on screen, reach a vector device as one
/// embedded image per point (a forces figure of the screen style was 227 KB of them). The item
/// lies over the whole chart and reads each series' points as it paints (the series keep the
/// data; the item holds only how they look), including the series' point labels.
class MarkerPathItem : public QGraphicsItem {
 public:
  /// How one series' markers look: `size_px` logical pixels across, outlined 1.2 px.
  struct Look {
    MarkerShape shape = MarkerShape::Circle;
    QColor fill;
    QColor outline;
    double size_px = 4.0;
    bool filled = true;
  };

  /// A child of `chart`, over it; hidden until the panel draws a vector figure.
  explicit MarkerPathItem(QChart* chart);

  /// Draws `series` (a series of the chart) with `look`; a series set again takes the new look.
  void setLook(QScatterSeries* series, const Look& look);
  /// Whether `series` is drawn: what its own visibility was when the vector figure began.
  void setShown(QScatterSeries* series, bool shown);
  /// Stops drawing `series` (before the chart deletes it).
  void remove(QScatterSeries* series);
  /// The series this item draws, in the order they were added.
  QList<QScatterSeries*> series() const;

  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  struct Entry {
    QScatterSeries* series = nullptr;
    Look look;
    bool shown = true;
  };

  QChart* chart_;
  QList<Entry> entries_;
};

}  // namespace apfm::plotter
