#pragma once

#include <atomic>
#include <functional>

#include "apfm/parameters.h"
#include "apfm/run.h"
#include "run_facts.h"

namespace apfm::plotter {

/// Figures over the whole run, for axes that stay still while the user scrubs.
struct RunExtents {
  double max_magnitude = 0.0;  ///< largest field value of any frame
  double max_range_m = 0.0;    ///< largest finite scan reading, capped at the range
  double median_step_s = 0.0;  ///< typical time between scans (0 when the run has no times)
  bool has_scans = false;
  bool has_poses = false;

  /// Grows the extents by one frame's facts.
  void include(const FrameFacts& frame);
};

/// What the plotter measures of a whole run once, as it opens it: the parameters it draws and
/// solves with, the axes' extents and every frame's facts (Series panel, series.csv). For a
/// one-hour bag that is 36,000 scans to solve, so RunLoader measures it on its thread, beside
/// the reading, and hands it to RunModel with the run; summarizeRun touches no QObject.
struct RunSummary {
  apfm::Parameters params;
  bool params_from_run = false;
  RunExtents extents;
  RunFacts facts;
};

/// The parameters a run is drawn and solved with: its recording's, else the defaults, at the
/// sensor's range where its frames are to be solved (a bag's). `from_run` says which.
apfm::Parameters runParameters(const apfm::Run& run, bool& from_run);

/// Typical time between the first scans of `run` (0 when it has no times).
double medianStepS(const apfm::Run& run);

/// Measures `run`. `progress` (0 to 1) and `cancel` as in FactsOptions; a cancelled summary is
/// incomplete and must not be used.
RunSummary summarizeRun(const apfm::Run& run, const std::function<void(double)>& progress = {},
                        const std::atomic<bool>* cancel = nullptr);

}  // namespace apfm::plotter
