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

  /// The menu's names of `files` (absolute paths): the file name, and for names that more than
  /// one of them share, " — " and the shortest end of the folder that tells them apart
  /// ("run.json — …/a" and "run.json — …/b"; the whole folder when one is the other's end).
  static QStringList labels(const QStringList& files);

 signals:
  void openRequested(const QString& path);

 private:
  void rebuildMenu();
  void store(const QStringList& files);

  QMenu* menu_;
};

}  // namespace apfm::plotter
