#pragma once

class QThreadPool;

namespace apfm::plotter {

/// The threads of the plotter's long jobs (loading a file, the what-if's re-solve, a benchmark
/// replay), kept apart from Qt's global pool. Qt 6.4's raster engine hands pieces of large fills
/// to the global pool and waits for them, and the off-thread drawing of the panels runs there
/// (OffThreadPainter): a job holding the global pool's threads would stop the window from
/// repainting, progress dialog included, until it finished.
QThreadPool* backgroundPool();

}  // namespace apfm::plotter
