#pragma once

#include <QHash>
#include <QList>
#include <QObject>
#include <QSet>
#include <QString>
#include <QStringList>

class QWidget;

namespace apfm::plotter {

/// Notes which panels got a paint event since the last reset, for the benchmarks that time a
/// frame until it is drawn (--bench-scrub, --bench-live). A panel counts as repainted when any
/// widget of its group painted (the details panel repaints only the labels that changed).
class PaintWatcher : public QObject {
 public:
  /// Watches `group` (its widgets' paint events) under `name`.
  void watch(const QString& name, const QList<QWidget*>& group);
  void reset() { painted_.clear(); }
  bool allPainted() const { return painted_.size() == names_.size(); }
  QStringList missing() const;

 protected:
  bool eventFilter(QObject* object, QEvent* event) override;

 private:
  QHash<QObject*, QString> group_of_;
  QSet<QString> names_;
  QSet<QString> painted_;
};

}  // namespace apfm::plotter
