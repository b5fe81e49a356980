#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace apfm::plotter {

/// The "Open Recent" list, kept in QSettings (newest first, at most 10, files that vanished are
/// dropped when the menu is shown).
class RecentFiles : public QObject {
  Q_OBJECT

 public:
  explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

  void add(const QString& path);
  QStringList files() const;

 signals:
  void openRequested(const QString& path);

 private:
  void rebuildMenu();
  void store(const QStringList& files);

  QMenu* menu_;
};

}  // namespace apfm::plotter
