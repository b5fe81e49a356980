#pragma once

#include <QMainWindow>
#include <QString>
#include <QStringList>
#include <vector>

#include "apfm/eval/run_metrics.h"

class QChartView;
class QTableWidget;

namespace apfm::plotter {

/// The results of `apfm evaluate` (a results.csv): the summary per method and difficulty as a
/// table, success rates per method and difficulty as bars, and the distributions of path
/// efficiency and clearance as box plots; every run in a table below, where a double-click
/// opens the run's recording (or its room, live) when `--record` kept them.
class ResultsWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// Reads `csv_path`; throws apfm::Error (nothing shown) on a bad file.
  explicit ResultsWindow(const QString& csv_path, QWidget* parent = nullptr);

  const std::vector<eval::RunMetrics>& rows() const { return rows_; }
  /// Where the recording of row `i` is, or "" when none was kept: `<room>_<method>.json`
  /// beside the CSV or in a folder beside it.
  QString recordingFor(int row) const;
  /// The room file of row `i`, or "".
  QString roomFor(int row) const;

  /// Writes the three charts (success rates, path efficiency, minimum clearance) into `dir` as
  /// `results_<chart>.<format>` for each of `formats` (png, svg, pdf), `size` logical pixels
  /// (points for SVG and PDF); returns their paths. Each file is written whole or not at all;
  /// throws apfm::Error naming the file when one cannot be written, or before writing anything
  /// when a format is none of FigureWriter::formats().
  QStringList exportCharts(const QString& dir, const QSize& size, const QStringList& formats) const;

 signals:
  /// A recording or a room file to open in the main window.
  void openRequested(const QString& path);

 private:
  QString findBeside(const QString& file_name) const;
  void openRow(int row);

  QString csv_path_;
  std::vector<eval::RunMetrics> rows_;
  QTableWidget* summary_table_ = nullptr;
  QTableWidget* runs_table_ = nullptr;
  QChartView* success_view_ = nullptr;
  QChartView* efficiency_view_ = nullptr;
  QChartView* clearance_view_ = nullptr;
};

}  // namespace apfm::plotter
