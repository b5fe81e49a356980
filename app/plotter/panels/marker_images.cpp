#include "panels/marker_images.h"

#include <QPainter>
#include <QPainterPath>

QImage markerImage(MarkerShape shape, const QColor& fill, const QColor& outline, int size_px,
                   bool filled) {
  constexpr int kScale = 2;
  const int side = size_px * kScale;
  QImage image(side, side, QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  const qreal pen_width = 1.2 * kScale;
  painter.setPen(QPen(outline, pen_width));
  painter.setBrush(filled ? QBrush(fill) : QBrush(Qt::NoBrush));
  const QRectF box(pen_width / 2, pen_width / 2, side - pen_width, side - pen_width);
  QPainterPath path;
  switch (shape) {
    case MarkerShape::Circle:
      path.addEllipse(box);
      break;
    case MarkerShape::Triangle:
      path.moveTo(box.center().x(), box.top());
      path.lineTo(box.bottomRight());
      path.lineTo(box.bottomLeft());
      path.closeSubpath();
      break;
    case MarkerShape::Diamond:
      path.moveTo(box.center().x(), box.top());
      path.lineTo(box.right(), box.center().y());
      path.lineTo(box.center().x(), box.bottom());
      path.lineTo(box.left(), box.center().y());
      path.closeSubpath();
      break;
  }
  painter.drawPath(path);
  return image;
}
