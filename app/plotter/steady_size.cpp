#include "steady_size.h"

#include <QWidget>

namespace apfm::plotter {

namespace {

bool isHeld(const QWidget* widget) {
  return widget->minimumSize() == widget->maximumSize() && !widget->minimumSize().isEmpty();
}

}  // namespace

void holdSteadySize(QWidget* widget) {
  const QSize wanted = widget->sizeHint().expandedTo(widget->minimumSizeHint());
  if (isHeld(widget)) {
    const QSize held = widget->minimumSize();
    if (wanted.width() <= held.width() && wanted.height() <= held.height()) return;
    widget->setFixedSize(wanted.expandedTo(held));
    return;
  }
  widget->setFixedSize(wanted.expandedTo(widget->minimumSize()));
}

void releaseSteadySize(QWidget* widget, const QSize& floor) {
  widget->setMinimumSize(floor);
  widget->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
}

}  // namespace apfm::plotter
