#include "panels/marker_images.h"

#include <QGuiApplication>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace apfm::plotter {

QImage markerImage(MarkerShape shape, const QColor& fill, const QColor& outline, int size_px,
                   bool filled) {
  // Exactly the device pixels the marker covers: a light marker that needs scaling goes through
  // Qt's smooth scaler (threaded, with locks) for each of the 360 points of a frame.
  const qreal ratio = qGuiApp ? qGuiApp->devicePixelRatio() : 1.0;
  const int kScale = std::max(1, static_cast<int>(std::lround(ratio)));
  const int side = size_px * kScale;
  QImage image(side, side, QImage::Format_ARGB32_Premultiplied);
  image.setDevicePixelRatio(kScale);
  image.fill(Qt::transparent);
  QPainter painter(&image);
  painter.scale(1.0 / kScale, 1.0 / kScale);
  painter.setRenderHint(QPainter::Antialiasing);
  const qreal pen_width = 1.2 * kScale;
  painter.setPen(QPen(outline, pen_width));
  painter.setBrush(filled ? QBrush(fill) : QBrush(Qt::NoBrush));
  const QRectF box(pen_width / 2, pen_width / 2, side - pen_width, side - pen_width);
  painter.drawPath(markerPath(shape, box));
  return image;
}

QPainterPath markerPath(MarkerShape shape, const QRectF& box) {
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
  return path;
}

}  // namespace apfm::plotter
