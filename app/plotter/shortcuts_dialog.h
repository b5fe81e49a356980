#pragma once

#include <QDialog>
#include <QList>
#include <QString>

class QAction;
class QTableWidget;

namespace apfm::plotter {

/// Help → Keyboard Shortcuts: every shortcut of a window, read from its actions when the dialog
/// opens (menus, toolbars, panels), so the list cannot fall behind the actions it lists.
class ShortcutsDialog : public QDialog {
  Q_OBJECT

 public:
  /// One action that has a shortcut.
  struct Entry {
    QAction* action = nullptr;
    QString name;   ///< the action's text without mnemonics and ellipsis
    QString keys;   ///< its shortcuts in the platform's words ("Ctrl+O"), ", " between them
    QString where;  ///< the menu it is in ("File"), or the toolbar or panel
  };

  /// The actions of `window` and of everything in it that have a shortcut, sorted by where and
  /// name.
  static QList<Entry> entries(const QWidget* window);

  explicit ShortcutsDialog(QWidget* window);

  /// The table shown: Action, Shortcut, Where.
  QTableWidget* table() const { return table_; }

 private:
  QTableWidget* table_;
};

}  // namespace apfm::plotter
