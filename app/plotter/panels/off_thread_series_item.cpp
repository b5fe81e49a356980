#include "panels/off_thread_series_item.h"

#include <QAreaSeries>
#include <QChart>
#include <QLineSeries>
#include <QPainter>
#include <QPolygonF>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <utility>

namespace apfm::plotter {

namespace {

/// Where a series' values land in the chart (linear axes): position = offset + scale * value.
struct AffineMap {
  QPointF offset;
  QPointF scale;

  QPointF operator()(const QPointF& value) const {
    return {offset.x() + scale.x() * value.x(), offset.y() + scale.y() * value.y()};
  }
};

/// The linear map of a value axis onto [from, to] (pixels), reversed axes included.
std::pair<double, double> axisMap(const QValueAxis* axis, double from, double to) {
  const double span = axis->max() - axis->min();
  if (!(span > 0.0)) return {from, 0.0};
  if (axis->isReverse()) std::swap(from, to);
  const double scale = (to - from) / span;
  return {from - axis->min() * scale, scale};
}

AffineMap mapOf(const QRectF& area, const QValueAxis* x_axis, const QValueAxis* y_axis) {
  const auto [x0, sx] = axisMap(x_axis, area.left(), area.right());
  const auto [y0, sy] = axisMap(y_axis, area.bottom(), area.top());
  return {QPointF(x0, y0), QPointF(sx, sy)};
}

/// What one series contributes, copied out of it so that the drawing can run on another thread.
struct Layer {
  AffineMap map;
  QList<QPointF> upper;  ///< a line's points, or an area's upper edge
  QList<QPointF> lower;  ///< an area's lower edge (empty for a line)
  bool area = false;
  QPen pen;
  QBrush brush;
};

/// The points as one polyline, a run broken where a value is not finite (Qt Charts drops it).
QList<QPolygonF> polylines(const QList<QPointF>& points, const AffineMap& map) {
  QList<QPolygonF> out(1);
  out.back().reserve(points.size());
  for (const QPointF& value : points) {
    if (!std::isfinite(value.x()) || !std::isfinite(value.y())) {
      if (!out.back().isEmpty()) out.append(QPolygonF());
      continue;
    }
    out.back().append(map(value));
  }
  return out;
}

/// Draws `points` as lines with the painter's pen (no fill).
void drawPolylines(QPainter& painter, const QList<QPointF>& points, const AffineMap& map) {
  painter.setBrush(Qt::NoBrush);
  for (const QPolygonF& line : polylines(points, map)) {
    if (line.size() > 1) painter.drawPolyline(line);
  }
}

/// The value at `x` of the segment from `a` to `b` (a.x() < x < b.x()).
double interpolate(const QPointF& a, const QPointF& b, double x) {
  return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
}

/// The value of the polyline `points` (x ascending, a jump as two points with the same x) just
/// right of `x` (the last point at x), clamped to its ends.
double valueRightOf(const QList<QPointF>& points, double x) {
  if (points.isEmpty()) return 0.0;
  const auto after = std::upper_bound(points.cbegin(), points.cend(), x,
                                      [](double v, const QPointF& p) { return v < p.x(); });
  if (after == points.cbegin()) return points.front().y();
  const QPointF& a = *(after - 1);
  if (a.x() == x || after == points.cend()) return a.y();
  return interpolate(a, *after, x);
}

/// The same just left of `x` (the first point at x).
double valueLeftOf(const QList<QPointF>& points, double x) {
  if (points.isEmpty()) return 0.0;
  const auto at = std::lower_bound(points.cbegin(), points.cend(), x,
                                   [](const QPointF& p, double v) { return p.x() < v; });
  if (at == points.cend()) return points.back().y();
  if (at->x() == x || at == points.cbegin()) return at->y();
  return interpolate(*(at - 1), *at, x);
}

/// An area between two polylines drawn as one quadrilateral per stretch where neither edge
/// bends, a rectangle where both are flat. Drawn as one polygon, the obstacle spans of a noisy
/// scan (a hundred vertical edges, in order) cost Qt's scanline converter a search through
/// every earlier edge of each row, which in order degenerates to a list: quadratic in the spans.
void drawArea(QPainter& painter, const Layer& layer) {
  if (!OffThreadPainter::isRaster(&painter)) {
    // A vector figure: one path, as Qt Charts writes an area (no rasterizer to spare).
    QPolygonF polygon;
    for (const QPointF& value : layer.upper) polygon.append(layer.map(value));
    for (auto it = layer.lower.crbegin(); it != layer.lower.crend(); ++it) {
      polygon.append(layer.map(*it));
    }
    painter.setPen(layer.pen);
    painter.setBrush(layer.brush);
    painter.drawPolygon(polygon);
    return;
  }
  QList<double> xs;
  xs.reserve(layer.upper.size() + layer.lower.size());
  for (const QPointF& p : layer.upper) xs.append(p.x());
  for (const QPointF& p : layer.lower) xs.append(p.x());
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  painter.save();
  // Without antialiasing a rectangle is a run of spans per row; with it, a rasterized outline.
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setPen(Qt::NoPen);
  painter.setBrush(layer.brush);
  for (qsizetype i = 0; i + 1 < xs.size(); ++i) {
    const double x0 = xs[i];
    const double x1 = xs[i + 1];
    const double top0 = valueRightOf(layer.upper, x0);
    const double top1 = valueLeftOf(layer.upper, x1);
    const double low0 = valueRightOf(layer.lower, x0);  // 0 without a lower edge
    const double low1 = valueLeftOf(layer.lower, x1);
    if (top0 == low0 && top1 == low1) continue;
    const QPointF a = layer.map({x0, top0});
    const QPointF b = layer.map({x1, top1});
    const QPointF c = layer.map({x1, low1});
    const QPointF d = layer.map({x0, low0});
    if (top0 == top1 && low0 == low1) {
      painter.fillRect(QRectF(a, c).normalized(), layer.brush);
    } else {
      painter.drawPolygon(QPolygonF({a, b, c, d}));
    }
  }
  painter.restore();
  if (layer.pen.style() == Qt::NoPen) return;
  painter.setPen(layer.pen);
  drawPolylines(painter, layer.upper, layer.map);
  drawPolylines(painter, layer.lower, layer.map);
}

void drawLayer(QPainter& painter, const Layer& layer) {
  if (layer.area) {
    drawArea(painter, layer);
    return;
  }
  painter.setPen(layer.pen);
  drawPolylines(painter, layer.upper, layer.map);
}

}  // namespace

OffThreadSeriesItem::OffThreadSeriesItem(QChart* chart) : QGraphicsObject(chart), chart_(chart) {
  // Qt Charts stacks its own items as background -1, plot area 0, shades 1, grid 2, axes 3,
  // series 4: just below the series draws these where Qt Charts drew them, first.
  setZValue(3.5);
  connect(chart, &QChart::plotAreaChanged, this, [this] { update(); });
}

void OffThreadSeriesItem::add(QAbstractSeries* series, QValueAxis* x_axis, QValueAxis* y_axis) {
  series->setParent(this);
  drawn_.append({series, x_axis, y_axis});
  const auto repaint = [this] { update(); };
  QXYSeries* points = qobject_cast<QXYSeries*>(series);
  if (auto* area = qobject_cast<QAreaSeries*>(series)) {
    points = area->upperSeries();
    connect(area, &QAreaSeries::colorChanged, this, repaint);
    connect(area, &QAreaSeries::borderColorChanged, this, repaint);
    if (area->lowerSeries())
      connect(area->lowerSeries(), &QXYSeries::pointsReplaced, this, repaint);
  }
  if (points) {
    // Panels replace whole series per frame; styles set pens and colours. A growing line (the
    // Series panel's while live) is appended to and trimmed at its front.
    connect(points, &QXYSeries::pointsReplaced, this, repaint);
    connect(points, &QXYSeries::pointAdded, this, repaint);
    connect(points, &QXYSeries::pointsRemoved, this, repaint);
    if (points == series) connect(points, &QXYSeries::penChanged, this, repaint);
  }
  connect(series, &QAbstractSeries::visibleChanged, this, repaint);
  for (QValueAxis* axis : {x_axis, y_axis}) {
    connect(axis, &QValueAxis::rangeChanged, this, repaint);
    connect(axis, &QValueAxis::reverseChanged, this, repaint);
  }
  update();
}

void OffThreadSeriesItem::remove(QAbstractSeries* series) {
  const auto at = std::find_if(drawn_.cbegin(), drawn_.cend(),
                               [series](const Drawn& drawn) { return drawn.series == series; });
  if (at == drawn_.cend()) return;
  drawn_.erase(at);
  delete series;
  update();
}

QList<QAbstractSeries*> OffThreadSeriesItem::drawnSeries(const QChart* chart) {
  QList<QAbstractSeries*> out;
  for (QGraphicsItem* child : chart->childItems()) {
    if (auto* item = dynamic_cast<OffThreadSeriesItem*>(child)) {
      for (const Drawn& drawn : std::as_const(item->drawn_)) out.append(drawn.series);
    }
  }
  return out;
}

QList<QAbstractSeries*> OffThreadSeriesItem::listedSeries(const QChart* chart) {
  return drawnSeries(chart) + chart->series();
}

QRectF OffThreadSeriesItem::boundingRect() const { return chart_->plotArea(); }

void OffThreadSeriesItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* /*option*/,
                                QWidget* /*widget*/) {
  const QRectF area = chart_->plotArea();
  QList<Layer> layers;
  for (const Drawn& drawn : std::as_const(drawn_)) {
    QAbstractSeries* series = drawn.series;
    if (!series->isVisible()) continue;
    Layer layer;
    layer.map = mapOf(area, drawn.x_axis, drawn.y_axis);
    if (auto* area_series = qobject_cast<QAreaSeries*>(series)) {
      if (!area_series->upperSeries()) continue;
      layer.area = true;
      layer.upper = area_series->upperSeries()->points();
      if (area_series->lowerSeries()) layer.lower = area_series->lowerSeries()->points();
      layer.pen = area_series->pen();
      layer.brush = area_series->brush();
    } else if (auto* line = qobject_cast<QXYSeries*>(series)) {
      layer.upper = line->points();
      layer.pen = line->pen();
    } else {
      continue;
    }
    layers.append(std::move(layer));
  }
  if (layers.isEmpty()) return;
  // A pixel beyond the plot area, as Qt Charts clips its series: a line along an edge (a scan
  // at its range) stays whole.
  const QRectF clip = area.adjusted(-1.0, -1.0, 1.0, 1.0);
  painter_.paint(painter, clip, 0.0, [layers, clip](QPainter& p) {
    p.setClipRect(clip, Qt::IntersectClip);
    for (const Layer& layer : layers) drawLayer(p, layer);
  });
}

}  // namespace apfm::plotter
