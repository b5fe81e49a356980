#include "panels/room_read_out.h"

#include <QLabel>
#include <QMouseEvent>

#include "panels/room_view.h"

namespace apfm::plotter {

RoomReadOut::RoomReadOut(RoomView* view)
    : QObject(view), view_(view), viewport_(view->viewport()), label_(new QLabel(viewport_)) {
  label_->setAttribute(Qt::WA_TransparentForMouseEvents);
  label_->setStyleSheet(
      QStringLiteral("QLabel { background: rgba(255, 255, 255, 225); color: black; border: 1px "
                     "solid #888; padding: 2px 4px; }"));
  label_->hide();
  viewport_->setMouseTracking(true);
  viewport_->installEventFilter(this);
}

QString RoomReadOut::hoverText() const {
  return label_ && label_->isVisible() ? label_->text() : QString();
}

void RoomReadOut::show(const QPoint& pos) {
  if (!view_->plotRect().contains(QPointF(pos))) {
    label_->hide();
    return;
  }
  const QPointF world = view_->mapToScene(pos);  // the scene is the world frame, in metres
  const auto metres = [](double v) { return QString::number(v, 'f', 2) + QStringLiteral(" m"); };
  label_->setText(QStringLiteral("x: %1\ny: %2").arg(metres(world.x()), metres(world.y())));
  label_->adjustSize();
  QPoint place = pos + QPoint(14, 14);
  if (place.x() + label_->width() > viewport_->width()) place.setX(pos.x() - 14 - label_->width());
  if (place.y() + label_->height() > viewport_->height()) {
    place.setY(pos.y() - 14 - label_->height());
  }
  label_->move(place);
  label_->show();
  label_->raise();
}

bool RoomReadOut::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_ || !label_) return false;
  if (event->type() == QEvent::MouseMove) {
    show(static_cast<QMouseEvent*>(event)->position().toPoint());
  } else if (event->type() == QEvent::Leave) {
    label_->hide();
  }
  return false;
}

}  // namespace apfm::plotter
