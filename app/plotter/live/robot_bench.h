#pragma once

#include <QTextStream>

namespace apfm::plotter {

class PlotterCommandLine;

/// `apfm-plotter --connect URL --bench-live N`: the window (1600x900, offscreen), connected and
/// following, until N frames came. Per frame drawn: the latency from its scan's message received
/// (RobotConnection's steady clock) to every panel repainted with it (scan, forces, room,
/// details, series); the GUI thread's stalls, as the gaps between ticks of a 1 ms timer; the
/// memory (VmRSS before connecting, VmHWM at the end) against the frames' own size (their
/// compact scans, ScanStore::bytes, and 32 bytes of time and pose each). Prints `key value`
/// lines (latency_median_ms, latency_p95_ms, latency_max_ms, stall_max_ms, ..., frames_own_kb,
/// rss_above_empty_kb, memory_ratio). Returns 0, or 1 when no frame came for 30 s.
int runRobotBench(const PlotterCommandLine& command_line, QTextStream& out, QTextStream& err);

}  // namespace apfm::plotter
