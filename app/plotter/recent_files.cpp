#include "recent_files.h"

#include <QAction>
#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace apfm::plotter {

namespace {
constexpr int kMaxRecent = 10;
const char* const kKey = "recentFiles";
}  // namespace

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
  for (const QString& file : list) {
    QAction* action = menu_->addAction(
        QStringLiteral("&%1  %2").arg(number++ % 10).arg(QFileInfo(file).fileName()));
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
