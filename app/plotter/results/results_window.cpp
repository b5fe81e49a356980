#include "results/results_window.h"

#include <QChartView>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPainter>
#include <QProgressDialog>
#include <QSplitter>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <cmath>
#include <limits>

#include "apfm/error.h"
#include "apfm/eval/results_csv.h"
#include "apfm/eval/summary.h"
#include "background_pool.h"
#include "error_line.h"
#include "figure_writer.h"
#include "panels/chart_context_menu.h"
#include "results/results_charts.h"
#include "results/runs_filter_model.h"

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

// Items of the runs table: the text shown, and the value sorted by (RunsFilterModel's sort
// role), so that numbers sort as numbers and an empty score sorts below every score.
QStandardItem* textItem(const std::string& text) {
  auto* item = new QStandardItem(QString::fromStdString(text));
  item->setData(QString::fromStdString(text), Qt::UserRole);
  return item;
}

QStandardItem* numberItem(double v, int decimals) {
  auto* item = new QStandardItem(number(v, decimals));
  item->setData(std::isfinite(v) ? v : -std::numeric_limits<double>::infinity(), Qt::UserRole);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

ResultsWindow::ResultsWindow(const QString& csv_path, QWidget* parent)
    : QMainWindow(parent),
      csv_path_(csv_path),
      rows_(eval::readResultsCsv(csv_path.toStdString())),
      benchmark_(std::any_of(rows_.begin(), rows_.end(),
                             [](const eval::RunMetrics& r) { return r.score.has_value(); })),
      replay_source_(eval::BenchmarkReplay::forResults(csv_path.toStdString())) {
  setWindowTitle(
      tr("%1 — %2 results")
          .arg(QFileInfo(csv_path).fileName(), benchmark_ ? tr("benchmark") : tr("evaluation")));
  fillSummary();
  fillRuns();

  auto* charts = new QTabWidget(this);
  charts->setObjectName(QStringLiteral("resultsCharts"));
  const QStringList tab_names = {tr("Score"), tr("Outcomes"), tr("Success"), tr("Path efficiency"),
                                 tr("Clearance")};
  const QStringList all_names = {QStringLiteral("score"), QStringLiteral("outcomes"),
                                 QStringLiteral("success"), QStringLiteral("path_efficiency"),
                                 QStringLiteral("min_clearance")};
  for (const QString& name : chartNames()) {
    auto* view = new QChartView(makeResultsChart(name, rows_, style_), this);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(360, 260);
    new ChartContextMenu(view);
    chart_views_[name] = view;
    charts->addTab(view, tab_names.value(static_cast<int>(all_names.indexOf(name))));
  }

  // The summary above, whole (a row per method and difficulty needs no scrolling); the charts
  // and the runs side by side below it.
  summary_table_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  summary_table_->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  summary_table_->resizeColumnsToContents();
  summary_table_->resizeRowsToContents();
  int table_height =
      summary_table_->horizontalHeader()->height() + 2 * summary_table_->frameWidth();
  for (int row = 0; row < summary_table_->rowCount(); ++row) {
    table_height += summary_table_->rowHeight(row);
  }
  summary_table_->setMinimumHeight(std::min(table_height, 360));
  summary_table_->setMaximumHeight(table_height);
  auto* runs = new QWidget(this);
  auto* runs_layout = new QVBoxLayout(runs);
  runs_layout->setContentsMargins(0, 0, 0, 0);
  runs_layout->addWidget(makeFilters());
  runs_layout->addWidget(runs_view_);
  auto* bottom = new QSplitter(Qt::Horizontal, this);
  bottom->addWidget(charts);
  bottom->addWidget(runs);
  bottom->setStretchFactor(0, 1);
  bottom->setStretchFactor(1, 1);
  // Half each: the runs table's wide columns scroll, the charts' labels cannot.
  bottom->setSizes({700, 700});
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(summary_table_);
  split->addWidget(bottom);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  setCentralWidget(split);
  resize(1400, 800);
  connect(&replay_watcher_, &QFutureWatcher<Replay>::finished, this,
          &ResultsWindow::replayFinished);
}

ResultsWindow::~ResultsWindow() {
  // A rebuild still running writes into replay_dir_: let it end first.
  replay_watcher_.waitForFinished();
}

void ResultsWindow::fillSummary() {
  QStringList headers = {tr("method"),           tr("difficulty"),         tr("runs"),
                         tr("success [95% CI]"), tr("collision [95% CI]"), tr("stuck [95% CI]")};
  if (benchmark_) headers << tr("timeout [95% CI]") << tr("mean score");
  headers << tr("steps") << tr("path efficiency") << tr("min clearance (m)")
          << tr("oscillation (°)") << tr("µs per scan");
  summary_table_ = makeTable(headers, this);
  summary_table_->setToolTip(tr("Medians of each figure; rates with 95% Wilson intervals"));
  const eval::Summary summary(rows_);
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
    QStringList cells = {QString::fromStdString(g.method),
                         g.difficulty.empty() ? tr("all") : QString::fromStdString(g.difficulty),
                         QString::number(g.runs),
                         percent(g.success),
                         percent(g.collision),
                         percent(g.stuck)};
    if (benchmark_) cells << percent(g.timeout) << number(g.mean_score, 4);
    cells << number(g.median_steps, 0) << number(g.median_path_efficiency, 3)
          << number(g.median_min_clearance_m, 3) << number(g.median_heading_oscillation_deg, 2)
          << number(g.median_compute_us, 1);
    setRow(summary_table_, i, cells);
  }
}

void ResultsWindow::fillRuns() {
  QStringList headers = {tr("room"), tr("difficulty"), tr("method"), tr("status")};
  if (benchmark_) headers << tr("score") << tr("time (s)");
  headers << tr("steps") << tr("path (m)") << tr("efficiency") << tr("min clearance (m)")
          << tr("mean clearance (m)") << tr("oscillation (°)");
  runs_model_ = new QStandardItemModel(0, static_cast<int>(headers.size()), this);
  runs_model_->setHorizontalHeaderLabels(headers);
  for (const auto& r : rows_) {
    QList<QStandardItem*> items = {textItem(r.room), textItem(r.difficulty), textItem(r.method),
                                   textItem(r.status)};
    if (benchmark_) {
      items << numberItem(r.score ? *r.score : NAN, 4) << numberItem(r.time_s, 1);
    }
    items << numberItem(r.steps, 0) << numberItem(r.path_length_m, 2)
          << numberItem(r.path_efficiency, 3) << numberItem(r.min_clearance_m, 3)
          << numberItem(r.mean_clearance_m, 3) << numberItem(r.heading_oscillation_deg, 2);
    runs_model_->appendRow(items);
  }
  runs_filter_ = new RunsFilterModel(this);
  runs_filter_->setSourceModel(runs_model_);
  runs_view_ = new QTableView(this);
  runs_view_->setObjectName(QStringLiteral("runsTable"));
  runs_view_->setModel(runs_filter_);
  runs_view_->setSortingEnabled(true);
  runs_view_->sortByColumn(-1, Qt::AscendingOrder);  // the CSV's order until a header is clicked
  runs_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  runs_view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  runs_view_->verticalHeader()->hide();
  runs_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  runs_view_->setToolTip(
      replay_source_ ? tr("Double-click a run to replay it (its recording, or the run rebuilt "
                          "from its world and the benchmark's protocol)")
                     : tr("Double-click a run to replay its recording (or open its room live)"));
  connect(runs_view_, &QTableView::doubleClicked, this,
          [this](const QModelIndex& index) { openRow(rowShownAt(index.row())); });
}

QWidget* ResultsWindow::makeFilters() {
  auto* bar = new QWidget(this);
  auto* layout = new QHBoxLayout(bar);
  layout->setContentsMargins(4, 2, 4, 2);
  auto* room = new QLineEdit(bar);
  room->setObjectName(QStringLiteral("roomFilter"));
  room->setPlaceholderText(benchmark_ ? tr("world (part of its name)") : tr("room"));
  room->setClearButtonEnabled(true);
  auto choices = [this, bar](const QString& name, std::string eval::RunMetrics::*field) {
    auto* combo = new QComboBox(bar);
    combo->setObjectName(name);
    combo->addItem(tr("all"), QString());
    std::vector<std::string> seen;
    for (const auto& r : rows_) {
      if (std::find(seen.begin(), seen.end(), r.*field) == seen.end()) seen.push_back(r.*field);
    }
    for (const auto& v : seen) combo->addItem(QString::fromStdString(v), QString::fromStdString(v));
    return combo;
  };
  QComboBox* method = choices(QStringLiteral("methodFilter"), &eval::RunMetrics::method);
  QComboBox* status = choices(QStringLiteral("statusFilter"), &eval::RunMetrics::status);
  shown_label_ = new QLabel(bar);
  shown_label_->setObjectName(QStringLiteral("shownRuns"));
  layout->addWidget(new QLabel(benchmark_ ? tr("World:") : tr("Room:"), bar));
  layout->addWidget(room, 2);
  layout->addWidget(new QLabel(tr("Method:"), bar));
  layout->addWidget(method, 1);
  layout->addWidget(new QLabel(tr("Status:"), bar));
  layout->addWidget(status, 1);
  layout->addWidget(shown_label_);
  connect(room, &QLineEdit::textChanged, this, [this](const QString& text) {
    runs_filter_->setRoomFilter(text);
    updateShownCount();
  });
  connect(method, &QComboBox::currentIndexChanged, this, [this, method](int i) {
    runs_filter_->setMethodFilter(method->itemData(i).toString());
    updateShownCount();
  });
  connect(status, &QComboBox::currentIndexChanged, this, [this, status](int i) {
    runs_filter_->setStatusFilter(status->itemData(i).toString());
    updateShownCount();
  });
  updateShownCount();
  return bar;
}

void ResultsWindow::updateShownCount() {
  shown_label_->setText(tr("%1 of %2 runs").arg(shownRuns()).arg(rows_.size()));
}

int ResultsWindow::rowShownAt(int visible_row) const {
  return runs_filter_->mapToSource(runs_filter_->index(visible_row, 0)).row();
}

int ResultsWindow::shownRuns() const { return runs_filter_->rowCount(); }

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
  if (row < 0) return;
  QString path = recordingFor(row);
  if (path.isEmpty() && replayed_.count(row)) path = replayed_[row];
  if (path.isEmpty() && replay_source_) {
    replay(row);
    return;
  }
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

void ResultsWindow::replay(int row) {
  if (replay_watcher_.isRunning()) return;  // one rebuild at a time; its dialog is up
  if (!replay_dir_) replay_dir_ = std::make_unique<QTemporaryDir>();
  const auto& r = rows_.at(static_cast<std::size_t>(row));
  replay_row_ = row;
  replay_progress_ = new QProgressDialog(
      tr("Rebuilding %1 with %2 from its world and the protocol…")
          .arg(QString::fromStdString(r.room), QString::fromStdString(r.method)),
      tr("Cancel"), 0, 0, this);
  replay_progress_->setWindowTitle(tr("Replay"));
  replay_progress_->setMinimumDuration(300);
  connect(replay_progress_, &QProgressDialog::canceled, this, [this] { replay_row_ = -1; });
  const eval::BenchmarkReplay source = *replay_source_;
  const std::string dir = replay_dir_->path().toStdString();
  replay_watcher_.setFuture(
      QtConcurrent::run(backgroundPool(), [source, room = r.room, method = r.method, dir] {
        Replay out;
        try {
          out.path = source.record(room, method, dir, &out.metrics);
        } catch (const std::exception& e) {
          out.error = e.what();
        }
        return out;
      }));
}

void ResultsWindow::replayFinished() {
  const Replay result = replay_watcher_.result();
  if (replay_progress_) {
    replay_progress_->deleteLater();
    replay_progress_ = nullptr;
  }
  const int row = std::exchange(replay_row_, -1);
  if (row < 0) return;  // cancelled: the run is not opened
  if (!result.error.empty()) {
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Cannot replay the run"),
                        errorLine(QString::fromStdString(result.error)), QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return;
  }
  const QString path = QString::fromStdString(result.path);
  replayed_[row] = path;
  if (!result.metrics.sameOutcome(rows_.at(static_cast<std::size_t>(row)))) {
    statusBar()->showMessage(tr("The rebuilt run differs from the CSV's row: the worlds, the "
                                "protocol or the program changed since the evaluation"),
                             10000);
  }
  emit openRequested(path);
}

QStringList ResultsWindow::chartNames() const { return resultsChartNames(rows_); }

QChartView* ResultsWindow::chartView(const QString& name) const {
  const auto it = chart_views_.find(name);
  return it == chart_views_.end() ? nullptr : it->second;
}

void ResultsWindow::setFigureStyle(const FigureStyle& style) {
  style_ = style;
  for (auto& [name, view] : chart_views_) {
    QChart* old = view->chart();
    view->setChart(makeResultsChart(name, rows_, style_));
    delete old;  // setChart leaves the old chart to its caller
  }
}

QStringList ResultsWindow::exportCharts(const QString& dir, const QSize& size,
                                        const QStringList& formats) const {
  FigureWriter::checkFormats(formats, QStringLiteral("results charts"));
  // Fresh charts in a scene of their own: a chart of the window would have to be shown (and
  // resized) before it lays itself out, and export must work with no window at all.
  const QStringList names = chartNames();
  const QRectF area(QPointF(0, 0), QSizeF(size));
  // One figure pixel per device pixel on the page: the charts have no screen to take it from.
  constexpr int kDpi = 96;
  QStringList written;
  for (const QString& name : names) {
    QGraphicsScene scene;
    QChart* chart = makeResultsChart(name, rows_, style_);
    scene.addItem(chart);  // the scene owns it now
    chart->setGeometry(area);
    // Laid out whole before it is drawn: turning the category labels (turnLabelsThatDoNotFit)
    // asks for a second layout, which the window's event loop would run and an export must.
    for (int pass = 0; pass < 3; ++pass) {
      QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
      chart->layout()->activate();
    }
    for (const QString& format : formats) {
      const QString title = QStringLiteral("results_") + name;
      const QString path = QDir(dir).filePath(title + "." + format);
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
