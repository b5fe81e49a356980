#include "panels/off_thread_painter.h"

#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QSemaphore>
#include <QThread>
#include <QThreadPool>
#include <cmath>

namespace apfm::plotter {

namespace {

// The Shared painters' image, one a thread (see OffThreadPainter::Buffer).
QImage& sharedBuffer() {
  thread_local QImage buffer;
  return buffer;
}

}  // namespace

bool OffThreadPainter::isRaster(const QPainter* painter) {
  const QPaintEngine* engine = painter->paintEngine();
  return engine && engine->type() == QPaintEngine::Raster;
}

void OffThreadPainter::paint(QPainter* painter, const QRectF& bounds, double pad_px,
                             const std::function<void(QPainter&)>& draw, bool unchanged) {
  QThreadPool* pool = QThreadPool::globalInstance();
  if (!isRaster(painter) || pool->contains(QThread::currentThread())) {
    drawn_ = false;
    draw(*painter);
    return;
  }
  // Everything below is in the device's logical pixels (the painter with no world transform).
  const QTransform world = painter->worldTransform();
  QPaintDevice* device = painter->device();
  QRectF visible = world.mapRect(bounds).adjusted(-pad_px, -pad_px, pad_px, pad_px);
  visible &= QRectF(0.0, 0.0, device->width(), device->height());
  if (painter->hasClipping()) visible &= world.mapRect(painter->clipBoundingRect());
  const QRect target = visible.toAlignedRect();
  if (target.isEmpty()) return;

  const qreal ratio = device->devicePixelRatioF();
  QImage& buffer = shared_ ? sharedBuffer() : buffer_;
  const bool reuse = !shared_ && unchanged && drawn_ && drawn_world_ == world &&
                     drawn_target_ == target && drawn_ratio_ == ratio;
  const QSize pixels(static_cast<int>(std::ceil(target.width() * ratio)),
                     static_cast<int>(std::ceil(target.height() * ratio)));
  if (!reuse && (buffer.width() < pixels.width() || buffer.height() < pixels.height())) {
    buffer = QImage(pixels.expandedTo(buffer.size()), QImage::Format_ARGB32_Premultiplied);
  }
  const QPainter::RenderHints hints = painter->renderHints();
  const auto render = [&] {
    buffer.setDevicePixelRatio(ratio);
    QPainter image_painter(&buffer);
    image_painter.setCompositionMode(QPainter::CompositionMode_Source);
    image_painter.fillRect(QRectF(QPointF(0.0, 0.0), QSizeF(pixels) / ratio), Qt::transparent);
    image_painter.setCompositionMode(QPainter::CompositionMode_SourceOver);
    image_painter.setClipRect(QRectF(QPointF(0.0, 0.0), QSizeF(target.size())));
    image_painter.setRenderHints(hints);
    image_painter.setWorldTransform(world * QTransform::fromTranslate(-target.x(), -target.y()));
    draw(image_painter);
  };
  if (!reuse) {
    QSemaphore done;
    if (pool->tryStart([&] {
          render();
          done.release();
        })) {
      done.acquire();
    } else {
      render();
    }
    drawn_ = true;
    drawn_world_ = world;
    drawn_target_ = target;
    drawn_ratio_ = ratio;
  }
  painter->save();
  painter->setWorldTransform(QTransform());
  painter->drawImage(QPointF(target.topLeft()), buffer, QRectF(QPointF(0.0, 0.0), QSizeF(pixels)));
  painter->restore();
}

}  // namespace apfm::plotter
