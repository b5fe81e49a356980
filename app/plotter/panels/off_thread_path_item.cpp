#include "panels/off_thread_path_item.h"

#include <QList>
#include <QPainter>
#include <QPolygonF>
#include <algorithm>

namespace apfm::plotter {

namespace {

/// The subpaths of `path` (lines only) in device pixels, each point at least half a pixel from
/// the one kept before it (a subpath's last point is always kept).
QList<QPolygonF> thinnedTrack(const QPainterPath& path, const QTransform& world) {
  QList<QPolygonF> out;
  for (int i = 0; i < path.elementCount(); ++i) {
    const QPainterPath::Element e = path.elementAt(i);
    const QPointF p = world.map(QPointF(e.x, e.y));
    if (e.isMoveTo() || out.isEmpty()) {
      out.append(QPolygonF{p});
      continue;
    }
    QPolygonF& line = out.back();
    const bool last = i + 1 == path.elementCount() || path.elementAt(i + 1).isMoveTo();
    const QPointF d = p - line.back();
    if (last || d.x() * d.x() + d.y() * d.y() >= 0.25) line.append(p);
  }
  return out;
}

}  // namespace

void OffThreadPathItem::setPieces(const QList<QPainterPath>& pieces, const QRectF& bounds) {
  prepareGeometryChange();
  pieces_ = pieces;
  pieces_bounds_ = bounds;
  update();
}

QRectF OffThreadPathItem::boundingRect() const {
  const QPen& pen = this->pen();
  // A cosmetic pen's width is in pixels, not scene units: the painter pads the pixels instead.
  const double half = pen.style() == Qt::NoPen || pen.isCosmetic() ? 0.0 : pen.widthF() / 2.0;
  QRectF bounds = path().elementCount() > 0 ? path().controlPointRect() : QRectF();
  if (!pieces_.isEmpty()) bounds = bounds.isNull() ? pieces_bounds_ : bounds.united(pieces_bounds_);
  return bounds.adjusted(-half, -half, half, half);
}

QPainterPath OffThreadPathItem::shape() const { return path(); }

void OffThreadPathItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option,
                              QWidget* widget) {
  if (path().isEmpty() && pieces_.isEmpty()) return;
  if (!OffThreadPainter::isRaster(painter)) {
    QGraphicsPathItem::paint(painter, option, widget);
    painter->setPen(pen());
    painter->setBrush(brush());
    for (const QPainterPath& piece : pieces_) painter->drawPath(piece);
    return;
  }
  // Copies: the drawing runs on another thread while this item stays untouched.
  const QPainterPath path = this->path();
  const QList<QPainterPath> pieces = pieces_;
  const QPen pen = this->pen();
  const QBrush brush = this->brush();
  const bool antialiasing = antialiasing_;
  const bool unchanged = path == drawn_path_ && pieces == drawn_pieces_ && pen == drawn_pen_ &&
                         brush == drawn_brush_ && antialiasing == drawn_antialiasing_;
  drawn_path_ = path;
  drawn_pieces_ = pieces;
  drawn_pen_ = pen;
  drawn_brush_ = brush;
  drawn_antialiasing_ = antialiasing;
  // A cosmetic pen reaches its width (and a round cap's) beyond the path's points on screen.
  const double pad_px = pen.style() == Qt::NoPen ? 1.0 : std::max(1.0, pen.widthF()) + 2.0;
  painter_.paint(
      painter, boundingRect(), pad_px,
      [path, pieces, pen, brush, antialiasing,
       thinned = thinned_ && pen.isCosmetic()](QPainter& p) {
        if (!antialiasing) p.setRenderHint(QPainter::Antialiasing, false);
        p.setPen(pen);
        p.setBrush(brush);
        if (!thinned) {
          if (!path.isEmpty()) p.drawPath(path);
          for (const QPainterPath& piece : pieces) p.drawPath(piece);
          return;
        }
        const QTransform world = p.worldTransform();
        QList<QPolygonF> lines = thinnedTrack(path, world);
        for (const QPainterPath& piece : pieces) lines += thinnedTrack(piece, world);
        p.setWorldTransform(QTransform());
        p.setBrush(Qt::NoBrush);
        for (const QPolygonF& line : lines) p.drawPolyline(line);
      },
      unchanged);
}

}  // namespace apfm::plotter
