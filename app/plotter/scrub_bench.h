#pragma once

#include <QString>
#include <QTextStream>

namespace apfm::plotter {

/// `apfm-plotter --bench-scrub FILE`: opens FILE in a 1600x900 window (offscreen), then moves
/// through every frame and, for each, times the switch until every panel has repainted.
/// Prints `frames`, `median_ms`, `p95_ms`, `max_ms` (wall time) and `median_cpu_ms`, `p95_cpu_ms`
/// (process CPU time) lines to `out`. Returns the exit code.
int runScrubBench(const QString& path, QTextStream& out, QTextStream& err);

}  // namespace apfm::plotter
