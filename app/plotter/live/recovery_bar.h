#pragma once

#include <QToolBar>

class QLabel;
class QPushButton;

namespace apfm::plotter {

/// The bar across the top of the window that offers a live run a killed plotter left behind:
/// what it is, Recover, Discard and a close button. It asks nothing before the window is
/// usable and never blocks: ignoring it, or closing it, keeps the journal for a later start.
class RecoveryBar : public QToolBar {
  Q_OBJECT

 public:
  explicit RecoveryBar(QWidget* parent = nullptr);

  /// Shows the bar with `text`.
  void offer(const QString& text);

  QPushButton* recoverButton() const { return recover_; }
  QPushButton* discardButton() const { return discard_; }
  QPushButton* dismissButton() const { return dismiss_; }
  QLabel* label() const { return label_; }

 signals:
  void recoverClicked();
  void discardClicked();
  /// Closed without a choice: the journal stays.
  void dismissed();

 private:
  QLabel* label_;
  QPushButton* recover_;
  QPushButton* discard_;
  QPushButton* dismiss_;
};

}  // namespace apfm::plotter
