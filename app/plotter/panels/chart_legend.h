#pragma once

#include <QColor>
#include <QFont>
#include <QGraphicsItem>
#include <QHash>
#include <QList>
#include <optional>

#include "panels/marker_images.h"

class QAbstractSeries;
class QChart;

namespace apfm::plotter {

/// A chart's legend, above or below the plot wrapping onto as many rows as its entries need (so
/// that no label is cut: Qt Charts' own legend lays its entries out in one row at the top or
/// bottom and elides them, "…", when a narrow figure has too little width), or left or right of
/// it in one column, an entry a row. Its entries are the chart's visible series that have a
/// name, those drawn off the GUI thread included (OffThreadSeriesItem::listedSeries; Qt's own
/// legend knows only the chart's series), each a stretch of the series' own pen (dash included,
/// so that grayscale prints tell the fields apart), its marker for a scatter series, or a swatch
/// of its fill for an area. The chart keeps the room it takes as a margin (relayout()).
class ChartLegend : public QGraphicsItem {
 public:
  /// A child of `chart`, drawn over it on its `side` (Qt::TopEdge, BottomEdge, LeftEdge or
  /// RightEdge).
  ChartLegend(QChart* chart, Qt::Edge side);

  void setSide(Qt::Edge side);
  Qt::Edge side() const { return side_; }
  void setFont(const QFont& font);
  void setTextColor(const QColor& color);
  /// How a scatter series' entry looks (its markers' shape); circles otherwise.
  void setMarkerShape(const QAbstractSeries* series, MarkerShape shape);
  /// The markers drawn along a line series (by an unnamed scatter series of its colour), shown
  /// on its entry's stretch of line; nullopt for a plain line.
  void setLineMarker(const QAbstractSeries* line, std::optional<MarkerShape> shape);
  std::optional<MarkerShape> lineMarker(const QAbstractSeries* line) const;
  /// The chart's margins (the default plus the rows' height, or the column's width, on the
  /// legend's side) and the rows for the chart's width and entries now; call after the entries
  /// or the chart's size changed.
  void relayout();
  /// The labels drawn, row by row (a column has one label a row; for tests and tooltips).
  QList<QStringList> rows() const;

  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  struct Entry {
    QAbstractSeries* series = nullptr;
    QString label;
    double width = 0.0;
  };

  bool column() const { return side_ == Qt::LeftEdge || side_ == Qt::RightEdge; }
  QList<QList<Entry>> layOut(double width) const;
  double sampleWidth() const;
  double rowHeight() const;
  void drawSample(QPainter& painter, const QAbstractSeries* series, const QRectF& box) const;

  QChart* chart_;
  Qt::Edge side_;
  QFont font_;
  QColor text_color_{Qt::black};
  QHash<const QAbstractSeries*, MarkerShape> shapes_;
  QHash<const QAbstractSeries*, MarkerShape> line_markers_;
  QList<QList<Entry>> rows_;
  double height_ = 0.0;  ///< the rows' height, pixels
  double width_ = 0.0;   ///< the widest row's width, pixels
};

}  // namespace apfm::plotter
