#include "panels/marker_path_item.h"

#include <QChart>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QScatterSeries>
#include <cmath>

namespace apfm::plotter {

MarkerPathItem::MarkerPathItem(QChart* chart) : QGraphicsItem(chart), chart_(chart) {
  // Over the series and their labels, as Qt Charts draws its markers.
  setZValue(1000.0);
  setVisible(false);
}

void MarkerPathItem::setLook(QScatterSeries* series, const Look& look) {
  for (Entry& entry : entries_) {
    if (entry.series == series) {
      entry.look = look;
      update();
      return;
    }
  }
  entries_.append({series, look, true});
  update();
}

void MarkerPathItem::setShown(QScatterSeries* series, bool shown) {
  for (Entry& entry : entries_) {
    if (entry.series == series) entry.shown = shown;
  }
  update();
}

void MarkerPathItem::remove(QScatterSeries* series) {
  entries_.removeIf([series](const Entry& entry) { return entry.series == series; });
  update();
}

QList<QScatterSeries*> MarkerPathItem::series() const {
  QList<QScatterSeries*> out;
  for (const Entry& entry : entries_) out.append(entry.series);
  return out;
}

QRectF MarkerPathItem::boundingRect() const {
  // The whole chart: point labels may stand outside the plot area (unclipped labels).
  return chart_->rect();
}

void MarkerPathItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* /*option*/,
                           QWidget* /*widget*/) {
  const QRectF area = chart_->plotArea();
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing);
  for (const Entry& entry : entries_) {
    if (!entry.shown || entry.series->points().isEmpty()) continue;
    const Look& look = entry.look;
    const double half = look.size_px / 2.0;
    const double pen_width = 1.2;
    // Qt's light marker image is this path in a box inset by half the pen.
    const double inner = std::max(0.5, look.size_px - pen_width);
    QPainterPath path;
    QList<QPointF> centres;
    for (const QPointF& value : entry.series->points()) {
      if (!std::isfinite(value.x()) || !std::isfinite(value.y())) continue;
      const QPointF at = chart_->mapToPosition(value, entry.series);
      // Markers outside the axes' ranges are not drawn, as Qt Charts clips its markers.
      if (!area.adjusted(-0.5, -0.5, 0.5, 0.5).contains(at)) continue;
      path.addPath(
          markerPath(look.shape, QRectF(at.x() - inner / 2.0, at.y() - inner / 2.0, inner, inner)));
      centres.append(at);
    }
    painter->setPen(QPen(look.outline, pen_width));
    painter->setBrush(look.filled ? QBrush(look.fill) : QBrush(Qt::NoBrush));
    painter->drawPath(path);
    if (!entry.series->pointLabelsVisible()) continue;
    // The label centred above its marker, as Qt Charts places point labels; our labels are
    // whole texts (no @xPoint placeholders).
    const QString label = entry.series->pointLabelsFormat();
    painter->setFont(entry.series->pointLabelsFont());
    painter->setPen(entry.series->pointLabelsColor());
    const QFontMetricsF metrics(entry.series->pointLabelsFont());
    for (const QPointF& at : centres) {
      const double width = metrics.horizontalAdvance(label);
      painter->drawText(QPointF(at.x() - width / 2.0, at.y() - half - metrics.descent() - 1.0),
                        label);
    }
  }
  painter->restore();
}

}  // namespace apfm::plotter
