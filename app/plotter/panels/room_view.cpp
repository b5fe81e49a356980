#include "panels/room_view.h"

#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>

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

void RoomView::fitHome() {
  if (home_.isEmpty()) return;
  // Large scene rect so that panning past the room stays possible once zoomed in.
  setSceneRect(home_.adjusted(-home_.width() * 2, -home_.height() * 2, home_.width() * 2,
                              home_.height() * 2));
  fitInView(home_, Qt::KeepAspectRatio);
  QTransform flip = transform();
  // fitInView keeps the current sign; world y is up, screen y is down.
  if (flip.m22() > 0) scale(1.0, -1.0);
  centerOn(home_.center());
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
  user_zoomed_ = false;
  fitHome();
  event->accept();
}

void RoomView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (!user_zoomed_) fitHome();
}
