#include "panels/chart_legend.h"

#include <QAreaSeries>
#include <QChart>
#include <QFontInfo>
#include <QFontMetricsF>
#include <QLineSeries>
#include <QPainter>
#include <QPainterPath>
#include <QPen>
#include <QScatterSeries>
#include <algorithm>
#include <cmath>

#include "panels/off_thread_series_item.h"

namespace apfm::plotter {
namespace {

/// The chart's own margin on every side (ChartPanel::makeChartView).
constexpr int kChartMargin = 6;

}  // namespace

ChartLegend::ChartLegend(QChart* chart, Qt::Edge side)
    : QGraphicsItem(chart), chart_(chart), side_(side) {
  setZValue(1000.0);
}

void ChartLegend::setSide(Qt::Edge side) {
  if (side_ == side) return;
  prepareGeometryChange();
  side_ = side;
  relayout();
}

void ChartLegend::setFont(const QFont& font) {
  font_ = font;
  // Laid out and drawn in scene pixels: a point size would be resolved again against the DPI of
  // the device that paints the chart (a PNG or PDF export), and the text would outgrow the
  // places measured for it, overlapping its neighbours and the axis title.
  const int pixels = QFontInfo(font).pixelSize();
  if (pixels > 0) font_.setPixelSize(pixels);
  relayout();
}

void ChartLegend::setTextColor(const QColor& color) {
  text_color_ = color;
  update();
}

void ChartLegend::setMarkerShape(const QAbstractSeries* series, MarkerShape shape) {
  shapes_.insert(series, shape);
}

void ChartLegend::setLineMarker(const QAbstractSeries* line, std::optional<MarkerShape> shape) {
  if (shape) {
    line_markers_.insert(line, *shape);
  } else {
    line_markers_.remove(line);
  }
  update();
}

std::optional<MarkerShape> ChartLegend::lineMarker(const QAbstractSeries* line) const {
  const auto it = line_markers_.constFind(line);
  return it == line_markers_.constEnd() ? std::nullopt : std::optional<MarkerShape>(*it);
}

double ChartLegend::sampleWidth() const {
  // Long enough for a dash pattern to show twice.
  return QFontMetricsF(font_).height() * 2.2;
}

double ChartLegend::rowHeight() const { return QFontMetricsF(font_).height() * 1.25; }

QList<QList<ChartLegend::Entry>> ChartLegend::layOut(double width) const {
  const QFontMetricsF metrics(font_);
  const double gap = metrics.height() * 0.35;     // between the sample and its label
  const double spacing = metrics.height() * 1.6;  // between entries, wider than `gap`
  QList<QList<Entry>> rows;
  double x = 0.0;
  for (QAbstractSeries* series : OffThreadSeriesItem::listedSeries(chart_)) {
    if (!series->isVisible() || series->name().isEmpty()) continue;
    Entry entry{series, series->name(), 0.0};
    entry.width = sampleWidth() + gap + metrics.horizontalAdvance(entry.label);
    if (rows.isEmpty() || (x > 0.0 && (column() || x + spacing + entry.width > width))) {
      rows.append(QList<Entry>{});
      x = 0.0;
    } else if (x > 0.0) {
      x += spacing;
    }
    rows.last().append(entry);
    x += entry.width;
  }
  return rows;
}

void ChartLegend::relayout() {
  const double width = chart_->size().width() - 2.0 * kChartMargin;
  rows_ = isVisible() && width > 0.0 ? layOut(width) : QList<QList<Entry>>{};
  const double height = rows_.isEmpty() ? 0.0 : rowHeight() * rows_.size() + 2.0;
  double widest = 0.0;
  if (column()) {
    for (const auto& row : std::as_const(rows_)) widest = std::max(widest, row.value(0).width);
  } else if (!rows_.isEmpty()) {
    widest = width;
  }
  if (height != height_ || widest != width_) {
    prepareGeometryChange();
    height_ = height;
    width_ = widest;
  }
  QMargins margins(kChartMargin, kChartMargin, kChartMargin, kChartMargin);
  const int room = static_cast<int>(std::ceil(height_));
  if (column()) {
    // The column and a gap of half a line before the axis' tick labels or the plot's edge.
    const int beside =
        rows_.isEmpty() ? 0
                        : static_cast<int>(std::ceil(width_ + 0.5 * QFontMetricsF(font_).height()));
    if (side_ == Qt::LeftEdge) {
      margins.setLeft(kChartMargin + beside);
    } else {
      margins.setRight(kChartMargin + beside);
    }
  } else if (side_ == Qt::TopEdge) {
    // The top tick label is centred on the plot's top edge: half of it stands above the plot,
    // where the rows would otherwise cover it.
    const int half_label =
        rows_.isEmpty() ? 0 : static_cast<int>(std::ceil(0.6 * QFontMetricsF(font_).height()));
    margins.setTop(kChartMargin + room + half_label);
  } else {
    margins.setBottom(kChartMargin + room);
  }
  if (chart_->margins() != margins) chart_->setMargins(margins);
  update();
}

QList<QStringList> ChartLegend::rows() const {
  QList<QStringList> out;
  for (const auto& row : rows_) {
    QStringList labels;
    for (const Entry& entry : row) labels << entry.label;
    out << labels;
  }
  return out;
}

QRectF ChartLegend::boundingRect() const {
  const QSizeF size = chart_->size();
  switch (side_) {
    case Qt::TopEdge:
      return QRectF(0.0, kChartMargin, size.width(), height_);
    case Qt::LeftEdge:
      return QRectF(kChartMargin, (size.height() - height_) / 2.0, width_, height_);
    case Qt::RightEdge:
      return QRectF(size.width() - kChartMargin - width_, (size.height() - height_) / 2.0, width_,
                    height_);
    default:
      return QRectF(0.0, size.height() - kChartMargin - height_, size.width(), height_);
  }
}

void ChartLegend::drawSample(QPainter& painter, const QAbstractSeries* series,
                             const QRectF& box) const {
  const double mid = box.center().y();
  if (const auto* scatter = qobject_cast<const QScatterSeries*>(series)) {
    const double side = std::min(box.height() * 0.7, scatter->markerSize());
    const QRectF marker(box.center().x() - side / 2.0, mid - side / 2.0, side, side);
    painter.setPen(QPen(scatter->borderColor(), 1.2));
    painter.setBrush(scatter->color());
    painter.drawPath(markerPath(shapes_.value(series, MarkerShape::Circle), marker));
  } else if (const auto* area = qobject_cast<const QAreaSeries*>(series)) {
    painter.setPen(area->pen());
    painter.setBrush(area->brush());
    painter.drawRect(QRectF(box.left(), mid - box.height() * 0.3, box.width(), box.height() * 0.6));
  } else if (const auto* line = qobject_cast<const QXYSeries*>(series)) {
    QPen pen = line->pen();
    // The stretch of a solid series is solid: the one long dash that makes a figure's series
    // one path (FigureStyle::pen) may start, on a short sample, in its gap.
    const QList<qreal> pattern = pen.dashPattern();
    if (pen.style() == Qt::CustomDashLine && !pattern.isEmpty() && pattern.front() > 1e3) {
      pen.setStyle(Qt::SolidLine);
    }
    pen.setDashOffset(0.0);
    painter.setPen(pen);
    painter.drawLine(QPointF(box.left(), mid), QPointF(box.right(), mid));
    if (const auto marker = line_markers_.constFind(series); marker != line_markers_.constEnd()) {
      const double side = box.height() * 0.6;
      painter.setPen(QPen(pen.color(), 1.2));
      painter.setBrush(Qt::NoBrush);
      painter.drawPath(
          markerPath(*marker, QRectF(box.center().x() - side / 2.0, mid - side / 2.0, side, side)));
    }
  }
}

void ChartLegend::paint(QPainter* painter, const QStyleOptionGraphicsItem* /*option*/,
                        QWidget* /*widget*/) {
  if (rows_.isEmpty()) return;
  const QFontMetricsF metrics(font_);
  const double gap = metrics.height() * 0.35;
  const double spacing = metrics.height() * 1.6;
  const QRectF bounds = boundingRect();
  painter->save();
  painter->setRenderHint(QPainter::Antialiasing);
  painter->setFont(font_);
  double y = bounds.top() + 1.0;
  for (const auto& row : rows_) {
    double row_width = 0.0;
    for (const Entry& entry : row) row_width += entry.width;
    row_width += spacing * static_cast<double>(row.size() - 1);
    // Each row centred, as Qt Charts centres its legend; a column's entries aligned on the left.
    double x = column() ? bounds.left() : bounds.left() + (bounds.width() - row_width) / 2.0;
    for (const Entry& entry : row) {
      drawSample(*painter, entry.series, QRectF(x, y, sampleWidth(), rowHeight()));
      painter->setPen(text_color_);
      painter->drawText(QRectF(x + sampleWidth() + gap, y, entry.width, rowHeight()),
                        Qt::AlignLeft | Qt::AlignVCenter, entry.label);
      x += entry.width + spacing;
    }
    y += rowHeight();
  }
  painter->restore();
}

}  // namespace apfm::plotter
