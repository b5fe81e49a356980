#include "panels/room_view.h"

#include <QFontMetricsF>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "panels/nice_ticks.h"

namespace apfm::plotter {

RoomView::RoomView(QGraphicsScene* scene, QWidget* parent) : QGraphicsView(scene, parent) {
  setRenderHint(QPainter::Antialiasing);
  setDragMode(QGraphicsView::ScrollHandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
  setFrameShape(QFrame::NoFrame);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setToolTip(tr("Wheel: zoom · drag: pan · double click: fit the room"));
}

void RoomView::setHomeRect(const QRectF& world) {
  // The same room again (a live run reset, an edit inside the room) keeps the user's zoom.
  if (world == home_) return;
  home_ = world;
  user_zoomed_ = false;
  fitHome();
}

void RoomView::setAxes(const Axes& axes) {
  axes_ = axes;
  if (!user_zoomed_) fitHome();
  viewport()->update();
}

QRectF RoomView::plotRect() const {
  const QRectF all = QRectF(viewport()->rect());
  if (!axes_.visible) return all;
  const QFontMetricsF metrics(axes_.font, viewport());
  // Room for the tick labels (five characters, "-10.5") and the axis titles.
  const double left = metrics.horizontalAdvance(QStringLiteral("-00.0")) + 2.2 * metrics.height();
  const double bottom = 2.6 * metrics.height();
  const double pad = 0.8 * metrics.height();
  return all.adjusted(left, pad, -pad, -bottom);
}

void RoomView::fitHome() {
  user_panned_ = false;
  if (home_.isEmpty()) return;
  // Large scene rect so that panning past the room stays possible once zoomed in.
  setSceneRect(home_.adjusted(-home_.width() * 2, -home_.height() * 2, home_.width() * 2,
                              home_.height() * 2));
  // To scale: one factor for both axes, world y up (screen y down), the home rect centred in the
  // frame rather than in the whole view.
  const QRectF inner = plotRect();
  if (inner.width() < 1.0 || inner.height() < 1.0) return;
  const double s = std::min(inner.width() / home_.width(), inner.height() / home_.height());
  setTransform(QTransform::fromScale(s, -s));
  const QPointF offset_px = QRectF(viewport()->rect()).center() - inner.center();
  centerOn(home_.center() + QPointF(offset_px.x() / s, -offset_px.y() / s));
}

QList<double> RoomView::ticks(bool horizontal) const {
  const QRectF inner = plotRect();
  const QTransform to_world = viewportTransform().inverted();
  const QPointF a = to_world.map(inner.topLeft());
  const QPointF b = to_world.map(inner.bottomRight());
  const double lo = horizontal ? std::min(a.x(), b.x()) : std::min(a.y(), b.y());
  const double hi = horizontal ? std::max(a.x(), b.x()) : std::max(a.y(), b.y());
  const double pixels = horizontal ? inner.width() : inner.height();
  // About one tick every 70 pixels, never more than 40 (a zoomed-out view).
  const double step = niceTickInterval(hi - lo, std::clamp(pixels / 70.0, 2.0, 40.0));
  QList<double> out;
  // Counted, not summed: a step below the values' resolution would never advance a sum.
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0; i < 200; ++i) {
    const double t = first + i * step;
    if (!(t <= hi + 1e-9 * step)) break;
    out.append(std::abs(t) < 1e-9 * step ? 0.0 : t);
  }
  return out;
}

void RoomView::drawBackground(QPainter* painter, const QRectF& rect) {
  QGraphicsView::drawBackground(painter, rect);
  if (!axes_.visible || !axes_.grid) return;
  QPen pen(axes_.grid_color, axes_.grid_width_px);
  pen.setCosmetic(true);
  painter->save();
  painter->setPen(pen);
  // One path for the whole grid: a single stroke in a vector figure.
  QPainterPath grid;
  for (double x : ticks(true)) {
    grid.moveTo(x, rect.top());
    grid.lineTo(x, rect.bottom());
  }
  for (double y : ticks(false)) {
    grid.moveTo(rect.left(), y);
    grid.lineTo(rect.right(), y);
  }
  painter->drawPath(grid);
  painter->restore();
}

void RoomView::drawForeground(QPainter* painter, const QRectF& rect) {
  QGraphicsView::drawForeground(painter, rect);
  if (!axes_.visible) return;
  painter->save();
  // From here on viewport pixels: the frame, ticks and labels keep their size at any zoom.
  painter->setTransform(viewportTransform().inverted(), true);
  const QRectF all = QRectF(viewport()->rect());
  const QRectF inner = plotRect();
  QPainterPath margins;
  margins.addRect(all);
  margins.addRect(inner);
  painter->fillPath(margins, axes_.background);
  painter->setFont(axes_.font);
  const QFontMetricsF metrics(axes_.font, viewport());
  const double tick = 0.35 * metrics.height();
  QPen pen(axes_.frame, 1.0);
  pen.setCosmetic(true);
  painter->setPen(pen);
  painter->setBrush(Qt::NoBrush);
  QPainterPath marks;
  marks.addRect(inner);
  const QTransform to_view = viewportTransform();
  const auto label = [](double value) {
    return QString::number(value, 'g', 4).replace(QLatin1Char('-'), QChar(0x2212));
  };
  QList<std::pair<QPointF, QString>> x_labels;
  for (double x : ticks(true)) {
    const double px = to_view.map(QPointF(x, 0.0)).x();
    marks.moveTo(px, inner.bottom());
    marks.lineTo(px, inner.bottom() + tick);
    x_labels.append({QPointF(px, inner.bottom() + tick), label(x)});
  }
  QList<std::pair<QPointF, QString>> y_labels;
  for (double y : ticks(false)) {
    const double py = to_view.map(QPointF(0.0, y)).y();
    marks.moveTo(inner.left() - tick, py);
    marks.lineTo(inner.left(), py);
    y_labels.append({QPointF(inner.left() - tick, py), label(y)});
  }
  painter->drawPath(marks);
  painter->setPen(axes_.text);
  const double h = metrics.height();
  for (const auto& [at, text] : x_labels) {
    painter->drawText(QRectF(at.x() - 40.0, at.y(), 80.0, h), Qt::AlignHCenter | Qt::AlignTop,
                      text);
  }
  for (const auto& [at, text] : y_labels) {
    painter->drawText(QRectF(at.x() - 80.0 - 2.0, at.y() - h / 2, 80.0, h),
                      Qt::AlignRight | Qt::AlignVCenter, text);
  }
  painter->drawText(QRectF(inner.left(), inner.bottom() + tick + h, inner.width(), h * 1.2),
                    Qt::AlignHCenter | Qt::AlignTop, tr("x (m)"));
  painter->translate(all.left() + 0.2 * h, inner.center().y());
  painter->rotate(-90.0);
  painter->drawText(QRectF(-inner.height() / 2, 0.0, inner.height(), h * 1.2),
                    Qt::AlignHCenter | Qt::AlignTop, tr("y (m)"));
  painter->restore();
}

void RoomView::fit() {
  user_zoomed_ = false;
  fitHome();
}

QRectF RoomView::shownWorld() const { return viewportTransform().inverted().mapRect(plotRect()); }

void RoomView::keepInView(const QPointF& world) {
  if (user_panned_ || shownWorld().contains(world)) return;
  const QRectF inner = plotRect();
  const QPointF offset_px = QRectF(viewport()->rect()).center() - inner.center();
  const double s = transform().m11();
  if (s <= 0.0) return;
  centerOn(world + QPointF(offset_px.x() / s, -offset_px.y() / s));
}

void RoomView::mouseMoveEvent(QMouseEvent* event) {
  // A drag pans (ScrollHandDrag): from then on the view stays where the user put it.
  if (event->buttons() & Qt::LeftButton) user_panned_ = true;
  QGraphicsView::mouseMoveEvent(event);
}

void RoomView::zoomBy(double factor) {
  user_zoomed_ = true;
  scale(factor, factor);
}

void RoomView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps != 0.0) zoomBy(std::pow(1.2, steps));
  event->accept();
}

void RoomView::mouseDoubleClickEvent(QMouseEvent* event) {
  fit();
  event->accept();
}

void RoomView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (!user_zoomed_) fitHome();
}

}  // namespace apfm::plotter
