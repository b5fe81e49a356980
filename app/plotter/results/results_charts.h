#pragma once

#include <QChart>
#include <QString>
#include <QStringList>
#include <vector>

#include "apfm/eval/run_metrics.h"
#include "figure_style.h"

namespace apfm::plotter {

/// The charts of a results table (apfm evaluate's CSV), by name, in the order the window shows
/// them: "score" (a benchmark's runs: the mean score per method with its 95% Student-t interval),
/// "outcomes" (success, collision and timeout or stuck rates per method with their 95% Wilson
/// intervals), "success" (per method and difficulty, when the runs have difficulties),
/// "path_efficiency" and "min_clearance" (box plots per method). Bars are coloured by method,
/// the same colour in every chart, and the legends name the methods.
QStringList resultsChartNames(const std::vector<eval::RunMetrics>& rows);

/// Chart `name` of resultsChartNames() drawn in `style` (fonts in points, the style's colours,
/// legend place, grid and titles); value axes tick at round steps. The caller owns the chart.
QChart* makeResultsChart(const QString& name, const std::vector<eval::RunMetrics>& rows,
                         const FigureStyle& style);

}  // namespace apfm::plotter
