#include "paint_watcher.h"

#include <QEvent>
#include <QWidget>
#include <algorithm>

namespace apfm::plotter {

void PaintWatcher::watch(const QString& name, const QList<QWidget*>& group) {
  for (QWidget* widget : group) {
    group_of_.insert(widget, name);
    widget->installEventFilter(this);
  }
  groups_[name] += group;
}

bool PaintWatcher::isShown(const QString& name) const {
  const QList<QWidget*> group = groups_.value(name);
  return std::any_of(group.cbegin(), group.cend(),
                     [](QWidget* w) { return w->isVisible() && !w->visibleRegion().isEmpty(); });
}

QStringList PaintWatcher::missing() const {
  QStringList out;
  for (auto it = groups_.cbegin(); it != groups_.cend(); ++it) {
    if (!painted_.contains(it.key()) && isShown(it.key())) out << it.key();
  }
  out.sort();
  return out;
}

QStringList PaintWatcher::shown() const {
  QStringList out;
  for (auto it = groups_.cbegin(); it != groups_.cend(); ++it) {
    if (isShown(it.key())) out << it.key();
  }
  out.sort();
  return out;
}

bool PaintWatcher::eventFilter(QObject* object, QEvent* event) {
  if (event->type() == QEvent::Paint) painted_.insert(group_of_.value(object));
  return false;
}

}  // namespace apfm::plotter
