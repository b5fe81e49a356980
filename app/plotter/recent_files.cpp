#include "recent_files.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>
#include <algorithm>

namespace apfm::plotter {

namespace {
constexpr int kMaxRecent = 10;
const char* const kKey = "recentFiles";
/// The last `count` folders of `folder_parts`, joined; "…/" before them when some are left out.
QString folderEnd(const QStringList& folder_parts, qsizetype count) {
  const QString end = folder_parts.mid(folder_parts.size() - count).join(QLatin1Char('/'));
  return count >= folder_parts.size() ? QLatin1Char('/') + end : QStringLiteral("…/") + end;
}

}  // namespace

QStringList RecentFiles::labels(const QStringList& files) {
  QStringList out;
  for (const QString& file : files) {
    const QFileInfo info(file);
    const QString name = info.fileName();
    const QStringList parts = info.absolutePath().split(QLatin1Char('/'), Qt::SkipEmptyParts);
    QList<QStringList> others;
    for (const QString& other : files) {
      const QFileInfo other_info(other);
      if (other != file && other_info.fileName() == name) {
        others.append(other_info.absolutePath().split(QLatin1Char('/'), Qt::SkipEmptyParts));
      }
    }
    if (others.isEmpty()) {
      out.append(name);
      continue;
    }
    // The fewest trailing folders no other file of the name ends with.
    qsizetype count = 1;
    for (; count < parts.size(); ++count) {
      const QStringList mine = parts.mid(parts.size() - count);
      const bool shared = std::any_of(others.begin(), others.end(), [&](const QStringList& o) {
        return o.size() >= count && o.mid(o.size() - count) == mine;
      });
      if (!shared) break;
    }
    out.append(name + QStringLiteral(" — ") + folderEnd(parts, count));
  }
  return out;
}

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) {
  connect(menu_, &QMenu::aboutToShow, this, &RecentFiles::rebuildMenu);
  rebuildMenu();
}

QStringList RecentFiles::files() const { return QSettings().value(kKey).toStringList(); }

void RecentFiles::store(const QStringList& files) { QSettings().setValue(kKey, files); }

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList list = files();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kMaxRecent) list.removeLast();
  store(list);
  rebuildMenu();
}

void RecentFiles::rebuildMenu() {
  menu_->clear();
  QStringList list = files();
  list.erase(std::remove_if(list.begin(), list.end(),
                            [](const QString& file) { return !QFileInfo::exists(file); }),
             list.end());
  int number = 1;
  const QStringList names = labels(list);
  for (qsizetype i = 0; i < list.size(); ++i) {
    const QString file = list[i];
    QString label = names[i];
    label.replace(QLatin1Char('&'), QStringLiteral("&&"));
    QAction* action = menu_->addAction(QStringLiteral("&%1  %2").arg(number++ % 10).arg(label));
    action->setToolTip(QDir::toNativeSeparators(file));
    action->setStatusTip(QDir::toNativeSeparators(file));
    connect(action, &QAction::triggered, this, [this, file] { emit openRequested(file); });
  }
  if (list.isEmpty()) {
    menu_->addAction(tr("No recent files"))->setEnabled(false);
  } else {
    menu_->addSeparator();
    connect(menu_->addAction(tr("Clear list")), &QAction::triggered, this, [this] {
      store({});
      rebuildMenu();
    });
  }
}

}  // namespace apfm::plotter
