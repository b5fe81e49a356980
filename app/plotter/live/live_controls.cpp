#include "live_controls.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

#include "live_session.h"

namespace apfm::plotter {

LiveControls::LiveControls(LiveSession* session, QWidget* parent)
    : QWidget(parent),
      session_(session),
      step_(new QPushButton(tr("&Step"), this)),
      run_(new QPushButton(tr("&Run"), this)),
      reset_(new QPushButton(tr("Rese&t"), this)),
      rate_(new QComboBox(this)),
      status_(new QLabel(this)) {
  step_->setToolTip(tr("One iteration of the navigation loop: scan, solve, drive"));
  run_->setToolTip(tr("Run the simulation at the chosen rate, or pause it"));
  reset_->setToolTip(tr("Start again from the room's start with the current parameters"));
  rate_->setToolTip(tr("Steps per second while running"));
  for (int rate : {1, 2, 5, 10, 30, 100}) {
    rate_->addItem(tr("%1 steps/s").arg(rate), static_cast<double>(rate));
  }
  rate_->addItem(tr("As fast as it goes"), 0.0);
  rate_->setCurrentIndex(3);

  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 0, 4, 0);
  layout->addWidget(new QLabel(tr("Live:"), this));
  layout->addWidget(step_);
  layout->addWidget(run_);
  layout->addWidget(rate_);
  layout->addWidget(reset_);
  layout->addWidget(status_);

  connect(step_, &QPushButton::clicked, session_, &LiveSession::step);
  connect(run_, &QPushButton::clicked, this, [this] {
    if (session_->isRunning()) {
      session_->pause();
    } else {
      session_->run();
    }
  });
  connect(reset_, &QPushButton::clicked, session_, &LiveSession::reset);
  connect(rate_, &QComboBox::currentIndexChanged, this, &LiveControls::applyRate);
  connect(session_, &LiveSession::runningChanged, this, &LiveControls::updateState);
  connect(session_, &LiveSession::started, this, &LiveControls::updateState);
  connect(session_, &LiveSession::ended, this, &LiveControls::updateState);
  connect(session_, &LiveSession::stopped, this, &LiveControls::updateState);
  applyRate();
  updateState();
}

void LiveControls::applyRate() { session_->setRate(rate_->currentData().toDouble()); }

void LiveControls::updateState() {
  const bool active = session_->isActive();
  const bool ended = active && session_->status() != apfm::sim::NavigationStatus::kRunning;
  step_->setEnabled(active && !ended && !session_->isRunning());
  run_->setEnabled(active && !ended);
  run_->setText(session_->isRunning() ? tr("&Pause") : tr("&Run"));
  reset_->setEnabled(active);
  if (!active) {
    status_->setText(tr("open a room to simulate"));
  } else if (ended) {
    status_->setText(tr("ended: <b>%1</b>")
                         .arg(QString::fromStdString(
                             apfm::sim::statusLabel(apfm::sim::statusName(session_->status())))));
  } else {
    status_->setText(session_->isRunning() ? tr("running") : tr("ready"));
  }
}

}  // namespace apfm::plotter
