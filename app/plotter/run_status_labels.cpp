#include "run_status_labels.h"

#include <QDir>
#include <QLabel>
#include <QStatusBar>
#include <optional>

#include "fixed_text.h"
#include "run_model.h"
#include "steady_size.h"

namespace apfm::plotter {

RunStatusLabels::RunStatusLabels(RunModel* model, QStatusBar* bar)
    : QObject(bar),
      model_(model),
      file_label_(new QLabel(bar)),
      frame_label_(new QLabel(bar)),
      safe_label_(new QLabel(bar)),
      status_label_(new QLabel(bar)) {
  file_label_->setToolTip(tr("The open file"));
  frame_label_->setToolTip(tr("Current frame (frames count from 0)"));
  safe_label_->setToolTip(tr("Safe direction of the current frame of each run, robot frame"));
  status_label_->setToolTip(tr("How the run ended"));
  bar->addWidget(file_label_, 1);
  bar->addPermanentWidget(frame_label_);
  bar->addPermanentWidget(safe_label_);
  bar->addPermanentWidget(status_label_);
  connect(model_, &RunModel::frameChanged, this, &RunStatusLabels::updateFrame);
  connect(model_, &RunModel::framesAppended, this, &RunStatusLabels::updateFrame);
  connect(model_, &RunModel::runChanged, this, [this] {
    for (QLabel* label : frameLabels()) releaseSteadySize(label);
    updateFile();
    updateFrame();
  });
  connect(model_, &RunModel::comparisonChanged, this, &RunStatusLabels::updateFrame);
  updateFile();
  updateFrame();
}

void RunStatusLabels::updateFile() {
  const QString source = model_->source();
  file_label_->setText(source.isEmpty() ? tr("No file open — File → Open or drop a file here")
                                        : QDir::toNativeSeparators(source));
}

void RunStatusLabels::updateFrame() {
  if (model_->isEmpty()) {
    frame_label_->setText(QString());
    safe_label_->setText(QString());
    status_label_->setText(QString());
    return;
  }
  frame_label_->setText(tr("Frame %1").arg(model_->frameText(model_->currentIndex())));
  const auto degrees = [](const std::optional<double>& safe) {
    return safe ? QStringLiteral("%1°").arg(fixedText(*safe, 1)) : QStringLiteral("–");
  };
  QString safe = tr("Safe direction %1").arg(degrees(model_->currentSeries().safe_angle_deg));
  for (const ComparedRun& run : model_->comparisons()) {
    safe += QStringLiteral(" · %1 %2").arg(run.name, degrees(run.series.safe_angle_deg));
  }
  safe_label_->setText(safe);
  // How the run ended, said loudest on the frame where it ended.
  const QString ended = model_->statusText();
  const bool last = model_->currentIndex() == model_->frameCount() - 1;
  status_label_->setText(ended.isEmpty() ? QString()
                         : last          ? tr("<b>%1</b>").arg(ended)
                                         : tr("ended: %1").arg(ended));
  for (QLabel* label : frameLabels()) holdSteadySize(label);
}

}  // namespace apfm::plotter
