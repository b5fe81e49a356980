#include "timeline_widget.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <algorithm>
#include <cmath>

#include "run_model.h"
#include "steady_size.h"

namespace apfm::plotter {

namespace {

constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0};
constexpr double kStepWithoutTimes_s = 0.1;
// The least width (pixels) of the frame box and the time label, so short texts do not jitter.
constexpr int kFieldWidthPx = 70;

/// Transport icons drawn in the palette's text colour, so they read on light and dark themes
/// alike (the style's media icons are dark grey on any background).
enum class Glyph { First, Back10, Back, Play, Pause, Next, Forward10, Last };

QIcon glyphIcon(Glyph glyph, const QColor& colour) {
  QPixmap pixmap(32, 32);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(Qt::NoPen);
  painter.setBrush(colour);
  const auto triangle = [&painter](double x, double width, bool right) {
    const double tip = right ? x + width : x;
    const double base = right ? x : x + width;
    painter.drawPolygon(QPolygonF({QPointF(base, 7), QPointF(tip, 16), QPointF(base, 25)}));
  };
  switch (glyph) {
    case Glyph::First:
      painter.drawRect(QRectF(7, 7, 3, 18));
      triangle(11, 14, false);
      break;
    case Glyph::Back10:
      triangle(3, 13, false);
      triangle(15, 13, false);
      break;
    case Glyph::Back:
      triangle(9, 13, false);
      break;
    case Glyph::Play:
      triangle(9, 16, true);
      break;
    case Glyph::Pause:
      painter.drawRect(QRectF(9, 7, 5, 18));
      painter.drawRect(QRectF(18, 7, 5, 18));
      break;
    case Glyph::Next:
      triangle(10, 13, true);
      break;
    case Glyph::Forward10:
      triangle(3, 13, true);
      triangle(15, 13, true);
      break;
    case Glyph::Last:
      triangle(7, 14, true);
      painter.drawRect(QRectF(22, 7, 3, 18));
      break;
  }
  return QIcon(pixmap);
}

QToolButton* buttonFor(QAction* action, QWidget* parent) {
  auto* button = new QToolButton(parent);
  button->setDefaultAction(action);
  button->setAutoRaise(true);
  return button;
}

}  // namespace

TimelineWidget::TimelineWidget(RunModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(8, 4, 8, 4);
  const auto makeAction = [this](Glyph glyph, const QString& text, const QKeySequence& key,
                                 const QString& tip) {
    auto* action = new QAction(text, this);
    action->setData(static_cast<int>(glyph));
    action->setShortcut(key);
    action->setShortcutContext(Qt::WindowShortcut);
    action->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    addAction(action);
    actions_.append(action);
    return action;
  };
  play_action_ =
      makeAction(Glyph::Play, tr("Play"), QKeySequence(Qt::Key_Space), tr("Play or pause"));
  QAction* first =
      makeAction(Glyph::First, tr("First frame"), QKeySequence(Qt::Key_Home), tr("First frame"));
  QAction* back10 =
      makeAction(Glyph::Back10, tr("Back 10"), QKeySequence(Qt::Key_PageUp), tr("10 frames back"));
  QAction* back = makeAction(Glyph::Back, tr("Previous frame"), QKeySequence(Qt::Key_Left),
                             tr("Previous frame"));
  QAction* next =
      makeAction(Glyph::Next, tr("Next frame"), QKeySequence(Qt::Key_Right), tr("Next frame"));
  QAction* fwd10 = makeAction(Glyph::Forward10, tr("Forward 10"), QKeySequence(Qt::Key_PageDown),
                              tr("10 frames forward"));
  QAction* last =
      makeAction(Glyph::Last, tr("Last frame"), QKeySequence(Qt::Key_End), tr("Last frame"));
  connect(play_action_, &QAction::triggered, this, &TimelineWidget::togglePlay);
  connect(first, &QAction::triggered, this, &TimelineWidget::goFirst);
  connect(last, &QAction::triggered, this, &TimelineWidget::goLast);
  connect(back, &QAction::triggered, this, [this] { step(-1); });
  connect(next, &QAction::triggered, this, [this] { step(1); });
  connect(back10, &QAction::triggered, this, [this] { step(-10); });
  connect(fwd10, &QAction::triggered, this, [this] { step(10); });

  play_button_ = buttonFor(play_action_, this);
  for (QAction* action : {first, back10, back}) layout->addWidget(buttonFor(action, this));
  layout->addWidget(play_button_);
  for (QAction* action : {next, fwd10, last}) layout->addWidget(buttonFor(action, this));

  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setToolTip(tr("Drag to scrub through the scans"));
  slider_->setFocusPolicy(Qt::ClickFocus);
  layout->addWidget(slider_, 1);

  frame_box_ = new QSpinBox(this);
  frame_box_->setToolTip(tr("Frame number (frames count from 0)"));
  frame_box_->setKeyboardTracking(false);
  frame_box_->setMinimumWidth(kFieldWidthPx);
  layout->addWidget(new QLabel(tr("Frame"), this));
  layout->addWidget(frame_box_);
  count_label_ = new QLabel(this);
  layout->addWidget(count_label_);
  time_label_ = new QLabel(this);
  time_label_->setMinimumWidth(kFieldWidthPx);
  layout->addWidget(time_label_);

  speed_box_ = new QComboBox(this);
  for (double speed : kSpeeds) speed_box_->addItem(QStringLiteral("%1×").arg(speed), speed);
  speed_box_->setCurrentIndex(2);
  speed_box_->setToolTip(tr("Playback speed (1× = the run's own time between scans)"));
  layout->addWidget(speed_box_);
  loop_box_ = new QCheckBox(tr("Loop"), this);
  loop_box_->setToolTip(tr("Start again at the first frame after the last"));
  layout->addWidget(loop_box_);

  connect(slider_, &QSlider::valueChanged, model_, &RunModel::setCurrentIndex);
  connect(frame_box_, &QSpinBox::valueChanged, model_, &RunModel::setCurrentIndex);
  connect(model_, &RunModel::frameChanged, this, &TimelineWidget::showIndex);
  connect(model_, &RunModel::runChanged, this, [this] {
    releaseSteadySize(frame_box_, QSize(kFieldWidthPx, 0));
    releaseSteadySize(count_label_);
    releaseSteadySize(time_label_, QSize(kFieldWidthPx, 0));
    updateRange();
  });
  connect(model_, &RunModel::framesAppended, this, &TimelineWidget::updateRange);
  connect(speed_box_, &QComboBox::currentIndexChanged, this, [this] {
    if (isPlaying()) timer_.start(intervalMs());
  });
  connect(&timer_, &QTimer::timeout, this, &TimelineWidget::advance);
  updateIcons();
  updateRange();
}

void TimelineWidget::updateIcons() {
  const QColor colour = palette().color(QPalette::Active, QPalette::ButtonText);
  for (QAction* action : actions_) {
    action->setIcon(glyphIcon(static_cast<Glyph>(action->data().toInt()), colour));
  }
}

void TimelineWidget::changeEvent(QEvent* event) {
  QWidget::changeEvent(event);
  if (event->type() == QEvent::PaletteChange) updateIcons();
}

double TimelineWidget::speed() const { return speed_box_->currentData().toDouble(); }

void TimelineWidget::setSpeed(double factor) {
  int best = 0;
  for (int i = 0; i < speed_box_->count(); ++i) {
    if (std::abs(speed_box_->itemData(i).toDouble() - factor) <
        std::abs(speed_box_->itemData(best).toDouble() - factor)) {
      best = i;
    }
  }
  speed_box_->setCurrentIndex(best);
}

bool TimelineWidget::loops() const { return loop_box_->isChecked(); }
void TimelineWidget::setLoops(bool loop) { loop_box_->setChecked(loop); }

int TimelineWidget::intervalMs() const {
  const double step_s =
      model_->extents().median_step_s > 0.0 ? model_->extents().median_step_s : kStepWithoutTimes_s;
  return std::max(1, static_cast<int>(std::lround(1000.0 * step_s / speed())));
}

void TimelineWidget::play() {
  if (model_->frameCount() < 2) return;
  if (model_->currentIndex() >= model_->frameCount() - 1) model_->setCurrentIndex(0);
  timer_.start(intervalMs());
  play_action_->setData(static_cast<int>(Glyph::Pause));
  play_action_->setText(tr("Pause"));
  updateIcons();
}

void TimelineWidget::pause() {
  timer_.stop();
  play_action_->setData(static_cast<int>(Glyph::Play));
  play_action_->setText(tr("Play"));
  updateIcons();
}

void TimelineWidget::togglePlay() {
  if (isPlaying()) {
    pause();
  } else {
    play();
  }
}

void TimelineWidget::step(int frames) { model_->setCurrentIndex(model_->currentIndex() + frames); }
void TimelineWidget::goFirst() { model_->setCurrentIndex(0); }
void TimelineWidget::goLast() { model_->setCurrentIndex(model_->frameCount() - 1); }

void TimelineWidget::advance() {
  const int last = model_->frameCount() - 1;
  if (model_->currentIndex() < last) {
    model_->setCurrentIndex(model_->currentIndex() + 1);
  } else if (loops()) {
    model_->setCurrentIndex(0);
  } else {
    pause();
  }
}

void TimelineWidget::updateRange() {
  const int count = model_->frameCount();
  const QSignalBlocker block_slider(slider_);
  const QSignalBlocker block_box(frame_box_);
  slider_->setRange(0, std::max(0, count - 1));
  slider_->setPageStep(10);
  frame_box_->setRange(0, std::max(0, count - 1));
  // The spin box holds the index; with this label it reads as RunModel::frameText does.
  count_label_->setText(tr("/ %1").arg(std::max(0, count - 1)));
  // A live run's count and range change at every frame (steady_size.h).
  holdSteadySize(count_label_);
  holdSteadySize(frame_box_);
  setEnabled(count > 0);
  if (count == 0) pause();
  showIndex(model_->currentIndex());
}

void TimelineWidget::showIndex(int index) {
  const QSignalBlocker block_slider(slider_);
  const QSignalBlocker block_box(frame_box_);
  slider_->setValue(std::max(0, index));
  frame_box_->setValue(std::max(0, index));
  const apfm::Frame* frame = model_->currentFrame();
  time_label_->setText(frame && frame->time_s ? tr("t = %1 s").arg(*frame->time_s, 0, 'f', 1)
                                              : QString());
  holdSteadySize(time_label_);
}

}  // namespace apfm::plotter
