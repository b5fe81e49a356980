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
/// widget of its group painted (the details panel repaints only the labels that changed); a
/// panel none of whose widgets is visible at the time asked (a tab behind another, a chart
/// shown once values come) is not waited for.
class PaintWatcher : public QObject {
 public:
  /// Watches `group` (its widgets' paint events) under `name`.
  void watch(const QString& name, const QList<QWidget*>& group);
  void reset() { painted_.clear(); }
  bool allPainted() const { return missing().isEmpty(); }
  /// The panels shown and not painted since the last reset.
  QStringList missing() const;
  /// The panels with a widget visible now.
  QStringList shown() const;

 protected:
  bool eventFilter(QObject* object, QEvent* event) override;

 private:
  bool isShown(const QString& name) const;

  QHash<QObject*, QString> group_of_;
  QHash<QString, QList<QWidget*>> groups_;
  QSet<QString> painted_;
};

}  // namespace apfm::plotter
