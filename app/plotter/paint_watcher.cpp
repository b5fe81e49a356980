#include "paint_watcher.h"

#include <QEvent>
#include <QWidget>

namespace apfm::plotter {

void PaintWatcher::watch(const QString& name, const QList<QWidget*>& group) {
  for (QWidget* widget : group) {
    group_of_.insert(widget, name);
    widget->installEventFilter(this);
  }
  names_.insert(name);
}

QStringList PaintWatcher::missing() const {
  QStringList out;
  for (const QString& name : names_) {
    if (!painted_.contains(name)) out << name;
  }
  return out;
}

bool PaintWatcher::eventFilter(QObject* object, QEvent* event) {
  if (event->type() == QEvent::Paint) painted_.insert(group_of_.value(object));
  return false;
}

}  // namespace apfm::plotter
