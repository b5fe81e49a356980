#include "recovery_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QStyle>

namespace apfm::plotter {

RecoveryBar::RecoveryBar(QWidget* parent)
    : QToolBar(tr("Interrupted live run"), parent),
      label_(new QLabel(this)),
      recover_(new QPushButton(tr("&Recover"), this)),
      discard_(new QPushButton(tr("&Discard"), this)),
      dismiss_(new QPushButton(this)) {
  setObjectName(QStringLiteral("recoveryBar"));
  setMovable(false);
  setFloatable(false);
  // Its own choices only: a View-menu toggle would show an empty bar.
  toggleViewAction()->setVisible(false);
  label_->setTextFormat(Qt::PlainText);
  recover_->setToolTip(tr("Save the journalled frames as a recording and open it"));
  discard_->setToolTip(tr("Delete the journal of the interrupted run"));
  dismiss_->setIcon(style()->standardIcon(QStyle::SP_TitleBarCloseButton));
  dismiss_->setFlat(true);
  dismiss_->setToolTip(tr("Not now: the journal is kept and offered again at the next start"));
  auto* row = new QWidget(this);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(6, 2, 6, 2);
  layout->addWidget(label_, 1);
  layout->addWidget(recover_);
  layout->addWidget(discard_);
  layout->addWidget(dismiss_);
  addWidget(row);
  connect(recover_, &QPushButton::clicked, this, &RecoveryBar::recoverClicked);
  connect(discard_, &QPushButton::clicked, this, &RecoveryBar::discardClicked);
  connect(dismiss_, &QPushButton::clicked, this, [this] {
    hide();
    emit dismissed();
  });
  hide();
}

void RecoveryBar::offer(const QString& text) {
  label_->setText(text);
  recover_->setEnabled(true);
  show();
}

}  // namespace apfm::plotter
