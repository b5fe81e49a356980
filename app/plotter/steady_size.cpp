#include "steady_size.h"

#include <QWidget>

namespace apfm::plotter {

void holdSteadySize(QWidget* widget) {
  // Held or not, its minimum is the size it may not shrink below. The setters change nothing
  // (and ask for no layout) when the size is the one held already.
  const QSize wanted = widget->sizeHint().expandedTo(widget->minimumSizeHint());
  widget->setFixedSize(wanted.expandedTo(widget->minimumSize()));
}

void releaseSteadySize(QWidget* widget, const QSize& floor) {
  widget->setMinimumSize(floor);
  widget->setMaximumSize(QWIDGETSIZE_MAX, QWIDGETSIZE_MAX);
}

}  // namespace apfm::plotter
