#pragma once

#include <QTextStream>

namespace apfm::plotter {

class PlotterCommandLine;

/// `apfm-plotter --connect URL --bench-live N`: the window (1600x900, offscreen, the Series tab
/// raised over the Forces, as a user watching a robot has it), connected and following, until N
/// frames came. Per frame drawn: the latency from its scan's message received (RobotConnection's
/// steady clock) to every panel on screen repainted with it (scan, room, details, series; a tab
/// behind another is not waited for); the GUI thread's stalls, as the gaps between ticks of a
/// 1 ms timer, and its own CPU time in each; the memory against the frames' own size (their
/// compact scans, ScanStore::bytes, and 32 bytes of time and pose each): the whole resident
/// size's growth (VmRSS before connecting, VmHWM at the end: memory_ratio) and the anonymous
/// memory's, from the empty window to its peak (memory_ratio_anon: without the library pages
/// first read while drawing). Prints `key value` lines (latency_median_ms, latency_p95_ms,
/// latency_max_ms, stall_max_ms, ..., frames_own_kb, rss_above_empty_kb, memory_ratio).
/// Returns 0, or 1 when no frame came for 30 s or one was not drawn in 5 s.
int runRobotBench(const PlotterCommandLine& command_line, QTextStream& out, QTextStream& err);

}  // namespace apfm::plotter
