#include "panels/off_thread_path_item.h"

#include <QPainter>
#include <algorithm>

namespace apfm::plotter {

QRectF OffThreadPathItem::boundingRect() const {
  const QPen& pen = this->pen();
  // A cosmetic pen's width is in pixels, not scene units: the painter pads the pixels instead.
  const double half = pen.style() == Qt::NoPen || pen.isCosmetic() ? 0.0 : pen.widthF() / 2.0;
  return path().controlPointRect().adjusted(-half, -half, half, half);
}

QPainterPath OffThreadPathItem::shape() const { return path(); }

void OffThreadPathItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option,
                              QWidget* widget) {
  if (!OffThreadPainter::isRaster(painter) || path().isEmpty()) {
    QGraphicsPathItem::paint(painter, option, widget);
    return;
  }
  // Copies: the drawing runs on another thread while this item stays untouched.
  const QPainterPath path = this->path();
  const QPen pen = this->pen();
  const QBrush brush = this->brush();
  const bool antialiasing = antialiasing_;
  // A cosmetic pen reaches its width (and a round cap's) beyond the path's points on screen.
  const double pad_px = pen.style() == Qt::NoPen ? 1.0 : std::max(1.0, pen.widthF()) + 2.0;
  painter_.paint(painter, boundingRect(), pad_px, [path, pen, brush, antialiasing](QPainter& p) {
    if (!antialiasing) p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(pen);
    p.setBrush(brush);
    p.drawPath(path);
  });
}

}  // namespace apfm::plotter
