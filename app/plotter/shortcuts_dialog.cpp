#include "shortcuts_dialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMenu>
#include <QSet>
#include <QTableWidget>
#include <QToolBar>
#include <QVBoxLayout>
#include <algorithm>

namespace apfm::plotter {

namespace {

QString plain(QString text) {
  text.remove(QLatin1Char('&'));
  if (text.endsWith(QStringLiteral("…"))) text.chop(1);
  if (text.endsWith(QLatin1String("..."))) text.chop(3);
  return text.trimmed();
}

/// "File → Open Recent" for a menu, the toolbar's or panel's title otherwise.
QString placeOf(const QAction* action) {
  for (QObject* object : action->associatedObjects()) {
    if (auto* menu = qobject_cast<QMenu*>(object)) {
      QStringList path{plain(menu->title())};
      for (QObject* up = menu->parent(); up; up = up->parent()) {
        if (auto* outer = qobject_cast<QMenu*>(up)) path.prepend(plain(outer->title()));
      }
      return path.join(QStringLiteral(" → "));
    }
  }
  for (QObject* object : action->associatedObjects()) {
    if (auto* bar = qobject_cast<QToolBar*>(object)) {
      for (QWidget* w = bar; w; w = w->parentWidget()) {
        if (!w->windowTitle().isEmpty()) return plain(w->windowTitle());
      }
    }
  }
  return QObject::tr("Window");
}

}  // namespace

QList<ShortcutsDialog::Entry> ShortcutsDialog::entries(const QWidget* window) {
  QList<QAction*> actions = window->findChildren<QAction*>();
  // Actions owned elsewhere but added to a widget of the window count too.
  for (const QWidget* widget : window->findChildren<QWidget*>()) actions += widget->actions();
  actions += window->actions();
  QSet<QAction*> seen;
  QList<Entry> out;
  for (QAction* action : actions) {
    if (seen.contains(action) || action->shortcuts().isEmpty()) continue;
    seen.insert(action);
    QStringList keys;
    for (const QKeySequence& key : action->shortcuts()) {
      keys.append(key.toString(QKeySequence::NativeText));
    }
    out.append({action, plain(action->text()), keys.join(QStringLiteral(", ")), placeOf(action)});
  }
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) {
    return a.where != b.where ? a.where < b.where : a.name < b.name;
  });
  return out;
}

ShortcutsDialog::ShortcutsDialog(QWidget* window)
    : QDialog(window), table_(new QTableWidget(this)) {
  setWindowTitle(tr("Keyboard Shortcuts"));
  const QList<Entry> list = entries(window);
  table_->setColumnCount(3);
  table_->setHorizontalHeaderLabels({tr("Action"), tr("Shortcut"), tr("Where")});
  table_->setRowCount(static_cast<int>(list.size()));
  for (int row = 0; row < list.size(); ++row) {
    const Entry& entry = list[row];
    table_->setItem(row, 0, new QTableWidgetItem(entry.name));
    table_->setItem(row, 1, new QTableWidgetItem(entry.keys));
    table_->setItem(row, 2, new QTableWidgetItem(entry.where));
    if (!entry.action->toolTip().isEmpty()) {
      table_->item(row, 0)->setToolTip(entry.action->toolTip());
    }
  }
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->resizeColumnsToContents();
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(table_);
  layout->addWidget(buttons);
  resize(520, 420);
}

}  // namespace apfm::plotter
