#include "panels/frame_details_panel.h"

#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "apfm/angles.h"
#include "apfm/parameters_file.h"
#include "bag_context.h"
#include "fixed_text.h"
#include "panels/obstacle_table_model.h"
#include "run_model.h"

namespace apfm::plotter {

namespace {

/// The look every table of the panel shares.
void styleTable(QTableView* table) {
  table->verticalHeader()->setVisible(false);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setAlternatingRowColors(true);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table->verticalHeader()->setDefaultSectionSize(22);
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent) {
  auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  table->setHorizontalHeaderLabels(headers);
  styleTable(table);
  return table;
}

QString jsonText(const nlohmann::json& value) {
  if (value.is_string()) return QString::fromStdString(value.get<std::string>());
  return QString::fromStdString(value.dump());
}

}  // namespace

FrameDetailsPanel::FrameDetailsPanel(RunModel* model, QWidget* parent)
    : Panel(model, tr("Frame details"), parent) {
  // The frame's texts change at every frame, and a label whose text changes asks its parents for
  // a new layout all the way up to the window (docks, menu bar, every panel): a tenth of the GUI
  // thread at 40 Hz. Inside a scroll area the request stops at its viewport, which lays out
  // only this panel.
  auto* scroll = new QScrollArea(this);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidgetResizable(true);
  auto* splitter = new QSplitter(Qt::Vertical, scroll);
  auto* top = new QWidget(splitter);
  auto* form = new QFormLayout(top);
  form_ = form;
  form->setContentsMargins(8, 6, 8, 6);
  form->setLabelAlignment(Qt::AlignRight);
  frame_ = new QLabel(top);
  time_ = new QLabel(top);
  pose_ = new QLabel(top);
  safe_ = new QLabel(top);
  status_ = new QLabel(top);
  clock_ = new QLabel(top);
  topics_ = new QLabel(top);
  topics_->setWordWrap(true);
  for (QLabel* label : {frame_, time_, pose_, safe_, status_, clock_, topics_}) {
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  }
  safe_->setToolTip(tr("The safe direction in the robot frame (0° ahead, positive to the left)"));
  form->addRow(tr("Frame:"), frame_);
  form->addRow(tr("Time:"), time_);
  form->addRow(tr("Pose (world):"), pose_);
  form->addRow(tr("Safe direction:"), safe_);
  form->addRow(tr("Run ended:"), status_);
  clock_->setToolTip(
      tr("When frame 0 was taken on the run's clock (a bag's first scan stamp); the times above "
         "count from it"));
  form->addRow(tr("Clock start:"), clock_);
  form->addRow(tr("Bag:"), topics_);

  runs_ = makeTable({tr("run"), tr("frame"), tr("safe (°)"), tr("ended")}, splitter);
  runs_->setToolTip(
      tr("Every run of the comparison at this moment; double click a name to "
         "rename the run"));
  runs_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  runs_->hide();
  connect(runs_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (item->column() == 0) this->model()->setRunName(item->row(), item->text().trimmed());
  });

  auto* middle = new QWidget(splitter);
  auto* middle_layout = new QVBoxLayout(middle);
  middle_layout->setContentsMargins(4, 0, 4, 0);
  obstacle_note_ = new QLabel(middle);
  middle_layout->addWidget(obstacle_note_);
  obstacle_model_ = new ObstacleTableModel(this);
  obstacles_ = new QTableView(middle);
  obstacles_->setModel(obstacle_model_);
  styleTable(obstacles_);
  obstacles_->setToolTip(tr("Obstacles of this frame: runs of beams closer than the threshold"));
  middle_layout->addWidget(obstacles_);

  parameters_ = makeTable({tr("parameter"), tr("value")}, splitter);
  parameters_->setToolTip(tr("Parameters of the run (defaults when the file has none)"));
  splitter->setStretchFactor(2, 2);
  splitter->setStretchFactor(3, 1);
  scroll->setWidget(splitter);
  contentLayout()->addWidget(scroll);
  showRun();
  showFrame();
  // The dock keeps the room its content needs, as it did without the scroll area: the tables
  // scroll themselves, the panel scrolls only when a text outgrows it.
  scroll->setMinimumSize(splitter->minimumSizeHint());
}

void FrameDetailsPanel::showComparison() { runs_->setVisible(model()->runCount() > 1); }

void FrameDetailsPanel::showRuns() {
  const RunModel& m = *model();
  const QSignalBlocker block(runs_);
  runs_->setRowCount(m.runCount());
  const auto degrees = [](const std::optional<double>& safe) {
    return safe ? fixedText(*safe, 1) : QStringLiteral("–");
  };
  // Items are kept and their texts set: this runs from the table's own itemChanged (a rename),
  // which must not see its item deleted under it.
  const auto cell = [this](int row, int column, const QString& text) {
    QTableWidgetItem* item = runs_->item(row, column);
    if (!item) {
      item = new QTableWidgetItem;
      if (column == 0) {
        item->setFlags(item->flags() | Qt::ItemIsEditable);
      } else {
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      }
      runs_->setItem(row, column, item);
    }
    if (item->text() != text) item->setText(text);
    return item;
  };
  for (int run = 0; run < m.runCount(); ++run) {
    const ComparedRun* other =
        run == 0 ? nullptr : &m.comparisons()[static_cast<std::size_t>(run - 1)];
    cell(run, 0, m.runName(run))->setForeground(m.runColour(run));
    const int matched = other ? other->matched : m.currentIndex();
    cell(run, 1, matched < 0 ? tr("none") : QString::number(matched));
    cell(run, 2, degrees(other ? other->series.safe_angle_deg : m.currentSeries().safe_angle_deg));
    const QString ended =
        other ? (other->run.meta ? RunModel::statusText(other->run.meta->status) : QString())
              : m.statusText();
    cell(run, 3, ended.isEmpty() ? QStringLiteral("–") : ended);
  }
}

void FrameDetailsPanel::showRun() {
  const auto& start = model()->run().start_time_ns;
  clock_->setText(start ? tr("%1 (UTC)").arg(isoUtc(*start)) : QString());
  form_->setRowVisible(clock_, start.has_value());
  // The bag's index and first scan: read once as it opens.
  const std::optional<BagContext> bag =
      model()->isEmpty() ? std::nullopt : readBagContext(model()->source().toStdString());
  if (bag) {
    const QString frame =
        bag->scan_frame_id.empty() ? tr("not known") : QString::fromStdString(bag->scan_frame_id);
    QString text = tr("scan %1 (%2), frame %3")
                       .arg(QString::fromStdString(bag->scan_topic),
                            QString::fromStdString(bag->scan_type), frame);
    text += bag->odom_topic.empty() ? tr("; no odometry (no poses)")
                                    : tr("; odometry %1 (%2)")
                                          .arg(QString::fromStdString(bag->odom_topic),
                                               QString::fromStdString(bag->odom_type));
    topics_->setText(text);
  } else {
    topics_->clear();
  }
  form_->setRowVisible(topics_, bag.has_value());
  const nlohmann::json params = apfm::parametersToJson(model()->parameters());
  parameters_->setRowCount(0);
  parameters_->setRowCount(static_cast<int>(params.size()));
  int row = 0;
  for (auto it = params.begin(); it != params.end(); ++it, ++row) {
    parameters_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(it.key())));
    parameters_->setItem(row, 1, new QTableWidgetItem(jsonText(it.value())));
  }
  parameters_->horizontalHeaderItem(1)->setText(
      model()->hasRunParameters() ? tr("value") : tr("value (default)"));
}

void FrameDetailsPanel::showFrame() {
  const apfm::Frame* frame = model()->currentFrame();
  const FrameSeries& s = model()->currentSeries();
  if (!frame) {
    for (QLabel* label : {frame_, time_, pose_, safe_, status_}) {
      label->setText(QStringLiteral("–"));
    }
    obstacle_note_->setText(tr("Obstacles"));
    obstacle_model_->setObstacles({});
    runs_->setRowCount(0);
    return;
  }
  const QString ended = model()->statusText();
  const bool last = model()->currentIndex() == model()->frameCount() - 1;
  status_->setText(ended.isEmpty() ? tr("not known (in progress, or not recorded)")
                   : last          ? tr("<b>%1</b> (this frame)").arg(ended)
                                   : ended);
  showRuns();
  frame_->setText(model()->frameText(model()->currentIndex()));
  time_->setText(frame->time_s ? tr("%1 s").arg(*frame->time_s, 0, 'f', 2) : tr("not recorded"));
  if (frame->pose_world) {
    const apfm::Pose2D& p = *frame->pose_world;
    pose_->setText(tr("x %1 m, y %2 m, heading %3°")
                       .arg(fixedText(p.x_m, 3), fixedText(p.y_m, 3),
                            fixedText(apfm::radToDeg(p.yaw_rad), 1)));
  } else {
    pose_->setText(tr("not recorded"));
  }
  if (s.safe_angle_deg) {
    safe_->setText(s.safe_angle_from_file
                       ? tr("<b>%1°</b>").arg(fixedText(*s.safe_angle_deg, 1))
                       : tr("<b>%1°</b> (smallest total)").arg(fixedText(*s.safe_angle_deg, 1)));
  } else {
    safe_->setText(tr("–"));
  }
  obstacle_note_->setText(
      s.obstacles_from_file ? tr("Obstacles (%1, from the file)").arg(s.obstacles.size())
                            : tr("Obstacles (%1, detected from the scan)").arg(s.obstacles.size()));
  obstacle_model_->setObstacles(s.obstacles);
}

}  // namespace apfm::plotter
