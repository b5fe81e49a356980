#include "results/results_window.h"

#include <QChartView>
#include <QDir>
#include <QFileInfo>
#include <QGraphicsScene>
#include <QHeaderView>
#include <QMessageBox>
#include <QPainter>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>

#include "apfm/error.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/summary.h"
#include "figure_writer.h"
#include "results/results_charts.h"

namespace apfm::plotter {
namespace {

QString percent(const eval::Proportion& p) {
  return QStringLiteral("%1% [%2, %3]")
      .arg(100 * p.rate, 0, 'f', 1)
      .arg(100 * p.low, 0, 'f', 1)
      .arg(100 * p.high, 0, 'f', 1);
}

QString number(double v, int decimals) {
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("–");
}

QTableWidget* makeTable(const QStringList& headers, QWidget* parent) {
  auto* t = new QTableWidget(0, static_cast<int>(headers.size()), parent);
  t->setHorizontalHeaderLabels(headers);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->setSelectionBehavior(QAbstractItemView::SelectRows);
  t->verticalHeader()->hide();
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  return t;
}

void setRow(QTableWidget* t, int row, const QStringList& cells) {
  for (int c = 0; c < cells.size(); ++c) t->setItem(row, c, new QTableWidgetItem(cells[c]));
}

}  // namespace

ResultsWindow::ResultsWindow(const QString& csv_path, QWidget* parent)
    : QMainWindow(parent),
      csv_path_(csv_path),
      rows_(eval::readResultsCsv(csv_path.toStdString())) {
  setWindowTitle(tr("%1 — evaluation results").arg(QFileInfo(csv_path).fileName()));
  const eval::Summary summary(rows_);

  summary_table_ =
      makeTable({tr("method"), tr("difficulty"), tr("runs"), tr("success [95% CI]"),
                 tr("collision [95% CI]"), tr("stuck [95% CI]"), tr("steps"), tr("path efficiency"),
                 tr("min clearance (m)"), tr("oscillation (°)"), tr("µs per scan")},
                this);
  summary_table_->setToolTip(tr("Medians of each figure; rates with 95% Wilson intervals"));
  std::vector<eval::GroupSummary> groups;
  for (const auto& m : summary.methods()) {
    groups.push_back(m);
    for (const auto& d : summary.byDifficulty()) {
      if (d.method == m.method) groups.push_back(d);
    }
  }
  summary_table_->setRowCount(static_cast<int>(groups.size()));
  for (int i = 0; i < static_cast<int>(groups.size()); ++i) {
    const auto& g = groups[static_cast<std::size_t>(i)];
    setRow(summary_table_, i,
           {QString::fromStdString(g.method),
            g.difficulty.empty() ? tr("all") : QString::fromStdString(g.difficulty),
            QString::number(g.runs), percent(g.success), percent(g.collision), percent(g.stuck),
            number(g.median_steps, 0), number(g.median_path_efficiency, 3),
            number(g.median_min_clearance_m, 3), number(g.median_heading_oscillation_deg, 2),
            number(g.median_compute_us, 1)});
  }

  runs_table_ = makeTable(
      {tr("room"), tr("difficulty"), tr("method"), tr("status"), tr("steps"), tr("path (m)"),
       tr("efficiency"), tr("min clearance (m)"), tr("mean clearance (m)"), tr("oscillation (°)")},
      this);
  runs_table_->setToolTip(tr("Double-click a run to replay its recording (or open its room live)"));
  runs_table_->setRowCount(static_cast<int>(rows_.size()));
  for (int i = 0; i < static_cast<int>(rows_.size()); ++i) {
    const auto& r = rows_[static_cast<std::size_t>(i)];
    setRow(runs_table_, i,
           {QString::fromStdString(r.room), QString::fromStdString(r.difficulty),
            QString::fromStdString(r.method), QString::fromStdString(r.status),
            QString::number(r.steps), number(r.path_length_m, 2), number(r.path_efficiency, 3),
            number(r.min_clearance_m, 3), number(r.mean_clearance_m, 3),
            number(r.heading_oscillation_deg, 2)});
  }
  connect(runs_table_, &QTableWidget::cellDoubleClicked, this,
          [this](int row, int) { openRow(row); });

  auto chartView = [this](QChart* chart) {
    auto* v = new QChartView(chart, this);
    v->setRenderHint(QPainter::Antialiasing);
    v->setMinimumSize(360, 260);
    return v;
  };
  success_view_ = chartView(makeSuccessChart(summary));
  efficiency_view_ = chartView(makeDistributionChart(
      rows_, tr("Path efficiency (runs that reached the goal)"),
      tr("straight distance / path length"), &eval::RunMetrics::path_efficiency, true));
  clearance_view_ = chartView(makeDistributionChart(rows_, tr("Minimum clearance"), tr("m"),
                                                    &eval::RunMetrics::min_clearance_m, false));
  auto* charts = new QTabWidget(this);
  charts->addTab(success_view_, tr("Success"));
  charts->addTab(efficiency_view_, tr("Path efficiency"));
  charts->addTab(clearance_view_, tr("Clearance"));

  auto* top = new QSplitter(Qt::Horizontal, this);
  top->addWidget(summary_table_);
  top->addWidget(charts);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(top);
  split->addWidget(runs_table_);
  setCentralWidget(split);
  resize(1400, 800);
}

QString ResultsWindow::findBeside(const QString& file_name) const {
  const QDir dir = QFileInfo(csv_path_).absoluteDir();
  if (dir.exists(file_name)) return dir.filePath(file_name);
  for (const QString& sub : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
    const QDir d(dir.filePath(sub));
    if (d.exists(file_name)) return d.filePath(file_name);
  }
  return {};
}

QString ResultsWindow::recordingFor(int row) const {
  const auto& r = rows_.at(static_cast<std::size_t>(row));
  // `evaluate --record` writes MCAP unless asked for JSON.
  const QString stem = QString::fromStdString(r.room + "_" + r.method);
  const QString mcap = findBeside(stem + QStringLiteral(".mcap"));
  return mcap.isEmpty() ? findBeside(stem + QStringLiteral(".json")) : mcap;
}

QString ResultsWindow::roomFor(int row) const {
  const auto& r = rows_.at(static_cast<std::size_t>(row));
  const QString kept = findBeside(QString::fromStdString(r.room + ".room.json"));
  return kept.isEmpty() ? findBeside(QString::fromStdString(r.room + ".json")) : kept;
}

void ResultsWindow::openRow(int row) {
  QString path = recordingFor(row);
  if (path.isEmpty()) path = roomFor(row);
  if (path.isEmpty()) {
    QMessageBox::information(
        this, tr("No recording"),
        tr("No recording or room of this run beside %1. Run apfm evaluate with "
           "--record DIR (a folder beside the CSV) to keep them.")
            .arg(csv_path_));
    return;
  }
  emit openRequested(path);
}

QStringList ResultsWindow::exportCharts(const QString& dir, const QSize& size,
                                        const QStringList& formats) const {
  FigureWriter::checkFormats(formats, QStringLiteral("results charts"));
  // Fresh charts in a scene of their own: a chart of the window would have to be shown (and
  // resized) before it lays itself out, and export must work with no window at all.
  const eval::Summary summary(rows_);
  auto makeChart = [&](int which) -> QChart* {
    if (which == 0) return makeSuccessChart(summary);
    if (which == 1) {
      return makeDistributionChart(rows_, tr("Path efficiency (runs that reached the goal)"),
                                   tr("straight distance / path length"),
                                   &eval::RunMetrics::path_efficiency, true);
    }
    return makeDistributionChart(rows_, tr("Minimum clearance"), tr("m"),
                                 &eval::RunMetrics::min_clearance_m, false);
  };
  const char* names[] = {"results_success", "results_path_efficiency", "results_min_clearance"};
  const QRectF area(QPointF(0, 0), QSizeF(size));
  // One figure pixel per device pixel on the page: the charts have no screen to take it from.
  constexpr int kDpi = 96;
  QStringList written;
  for (int which = 0; which < 3; ++which) {
    QGraphicsScene scene;
    QChart* chart = makeChart(which);
    scene.addItem(chart);  // the scene owns it now
    chart->setGeometry(area);
    for (const QString& format : formats) {
      const QString path = QDir(dir).filePath(QString(names[which]) + "." + format);
      const QString title = QString::fromLatin1(names[which]);
      auto draw = [&](QPainter& p) {
        p.setRenderHint(QPainter::Antialiasing);
        scene.render(&p, area, area);
      };
      if (format == QLatin1String("png")) {
        QImage image(size, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        {
          QPainter p(&image);
          draw(p);
        }
        FigureWriter::writePng(path, image);
      } else if (format == QLatin1String("svg")) {
        FigureWriter::writeSvg(path, size, kDpi, title, draw);
      } else {
        FigureWriter::writePdf(path, size, kDpi, title, draw);
      }
      written << path;
    }
  }
  return written;
}

}  // namespace apfm::plotter
