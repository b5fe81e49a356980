#pragma once

#include <QChart>
#include <string>
#include <vector>

#include "apfm/eval/run_metrics.h"
#include "apfm/eval/summary.h"

namespace apfm::plotter {

/// Success rate (%) per method, one bar set per difficulty ("all" when the runs have none).
QChart* makeSuccessChart(const eval::Summary& summary);
/// Box plots of one figure of the runs, one box per method; `reached_only` keeps the runs that
/// reached the goal (path efficiency means little for the others).
QChart* makeDistributionChart(const std::vector<eval::RunMetrics>& rows, const QString& title,
                              const QString& axis_title, double eval::RunMetrics::*figure,
                              bool reached_only);

}  // namespace apfm::plotter
