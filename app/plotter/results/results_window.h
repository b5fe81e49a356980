#pragma once

#include <QFutureWatcher>
#include <QMainWindow>
#include <QString>
#include <QStringList>
#include <map>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "apfm/eval/benchmark_replay.h"
#include "apfm/eval/run_metrics.h"
#include "figure_style.h"

class QChartView;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressDialog;
class QStandardItemModel;
class QTableView;
class QTableWidget;
class QTemporaryDir;

namespace apfm::plotter {

class RunsFilterModel;

/// The results of `apfm evaluate` (a results.csv): the summary per method and difficulty as a
/// table, the outcomes' rates per method (and success per difficulty) as bars with their
/// intervals, and the distributions of path efficiency and clearance as box plots; every run in a
/// table below, sorted by any column and filtered by world, method and status, where a double-click
/// opens the run's recording (or its room, live) when `--record` kept them. A benchmark's results
/// (BARN: runs with a score) add the time and score of each run and the mean score and timeout rate
/// of each method, a chart of the mean scores, and a run that was not recorded is rebuilt from its
/// world and the protocol (`<csv>.benchmark.json`) on a worker thread, then opened.
class ResultsWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Reads `csv_path` (and the benchmark file beside it, when there is one); throws
  /// apfm::Error (nothing shown) on a bad file.
  explicit ResultsWindow(const QString& csv_path, QWidget* parent = nullptr);
  ~ResultsWindow() override;

  const std::vector<eval::RunMetrics>& rows() const { return rows_; }
  /// True when the runs carry a benchmark's score.
  bool isBenchmark() const { return benchmark_; }
  /// Where the recording of row `i` is, or "" when none was kept: `<room>_<method>.json`
  /// beside the CSV or in a folder beside it.
  QString recordingFor(int row) const;
  /// The room file of row `i`, or "".
  QString roomFor(int row) const;
  /// The row of rows() shown at line `visible_row` of the runs table (sorted and filtered).
  int rowShownAt(int visible_row) const;
  /// How many runs the filters let through.
  int shownRuns() const;

  /// The charts' names (resultsChartNames): one tab each, one file each in exportCharts().
  QStringList chartNames() const;
  /// The tab of chart `name` (nullptr for a name not in chartNames()).
  QChartView* chartView(const QString& name) const;
  /// Draws the charts (tabs and exports) in `style`.
  void setFigureStyle(const FigureStyle& style);
  const FigureStyle& figureStyle() const { return style_; }
  /// The summary table (one row per method and difficulty).
  QTableWidget* summaryTable() const { return summary_table_; }

  /// Writes the charts into `dir` as `results_<chart>.<format>` for each of `formats` (png,
  /// svg, pdf), `size` logical pixels (points for SVG and PDF), in figureStyle(); returns their
  /// paths. Each file is written whole or not at all;
  /// throws apfm::Error naming the file when one cannot be written, or before writing anything
  /// when a format is none of FigureWriter::formats().
  QStringList exportCharts(const QString& dir, const QSize& size, const QStringList& formats) const;

 signals:
  /// A recording or a room file to open in the main window.
  void openRequested(const QString& path);

 private:
  /// A rebuilt run: its recording and the row it measured (to compare with the CSV's).
  struct Replay {
    std::string path;
    eval::RunMetrics metrics;
    std::string error;
  };

  QString findBeside(const QString& file_name) const;
  void fillSummary();
  void fillRuns();
  QWidget* makeFilters();
  void updateShownCount();
  void openRow(int row);
  void replay(int row);
  void replayFinished();

  QString csv_path_;
  std::vector<eval::RunMetrics> rows_;
  bool benchmark_ = false;
  std::optional<eval::BenchmarkReplay> replay_source_;
  QTableWidget* summary_table_ = nullptr;
  QStandardItemModel* runs_model_ = nullptr;
  RunsFilterModel* runs_filter_ = nullptr;
  QTableView* runs_view_ = nullptr;
  QLabel* shown_label_ = nullptr;
  FigureStyle style_ = FigureStyle::screen();
  std::map<QString, QChartView*> chart_views_;
  // Rebuilt runs live in a folder of the window's own, one recording per run, reused.
  std::unique_ptr<QTemporaryDir> replay_dir_;
  std::map<int, QString> replayed_;
  QFutureWatcher<Replay> replay_watcher_;
  QProgressDialog* replay_progress_ = nullptr;
  int replay_row_ = -1;
};

}  // namespace apfm::plotter
