#include "changed_frames_strip.h"

#include <QMouseEvent>
#include <QPainter>
#include <cmath>
#include <utility>

#include "run_model.h"

namespace apfm::plotter {

ChangedFramesStrip::ChangedFramesStrip(RunModel* model, QWidget* parent)
    : QWidget(parent), model_(model) {
  setMinimumWidth(200);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  connect(model_, &RunModel::runChanged, this, [this] { setChangedFrames({}); });
  connect(model_, &RunModel::frameChanged, this, qOverload<>(&QWidget::update));
}

void ChangedFramesStrip::setChangedFrames(std::vector<std::size_t> changed) {
  changed_ = std::move(changed);
  setToolTip(changed_.empty()
                 ? QString()
                 : tr("%n frame(s) where the re-solved safe direction differs from the "
                      "recorded one; click to go to one",
                      nullptr, static_cast<int>(changed_.size())));
  update();
}

QSize ChangedFramesStrip::sizeHint() const { return {400, 10}; }

double ChangedFramesStrip::xOf(std::size_t frame) const {
  const int count = model_->frameCount();
  if (count <= 1) return width() / 2.0;
  return 4.0 + (width() - 8.0) * static_cast<double>(frame) / (count - 1);
}

void ChangedFramesStrip::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const QColor mark = palette().color(QPalette::Highlight);
  painter.setPen(QPen(mark, 2.0));
  for (std::size_t frame : changed_) {
    const double x = xOf(frame);
    painter.drawLine(QPointF(x, 1), QPointF(x, height() - 1));
  }
  if (model_->currentIndex() >= 0) {
    painter.setPen(QPen(palette().color(QPalette::WindowText), 1.0));
    const double x = xOf(static_cast<std::size_t>(model_->currentIndex()));
    painter.drawLine(QPointF(x, 0), QPointF(x, height()));
  }
}

void ChangedFramesStrip::mousePressEvent(QMouseEvent* event) {
  if (changed_.empty()) return;
  const double x = event->position().x();
  std::size_t best = changed_.front();
  for (std::size_t frame : changed_) {
    if (std::abs(xOf(frame) - x) < std::abs(xOf(best) - x)) best = frame;
  }
  model_->setCurrentIndex(static_cast<int>(best));
}

}  // namespace apfm::plotter
