#pragma once

#include <QColor>
#include <QString>

#include "apfm/parameters.h"
#include "apfm/run.h"
#include "frame_series.h"

namespace apfm::plotter {

/// One run shown beside the model's main run on the same timeline: another recording, a
/// paper-node file, or the same scans re-solved (`apfm resolve`, the what-if). RunModel keeps it
/// with the frame that matches the main run's current frame already converted.
struct ComparedRun {
  apfm::Run run;
  QString name;   ///< shown in legends and tables; the file name unless the user renamed it
  QColor colour;  ///< from Theme::runColour, by the run's place in the comparison
  apfm::Parameters params;
  bool params_from_run = false;
  /// The run has the main run's scans (frame for frame): frames match by index, else by time.
  bool by_index = false;
  /// Made by the what-if from the main run (there is at most one; it is replaced, not added).
  bool what_if = false;
  /// The frame matching the main run's current frame, -1 when none does (a shorter run, or a
  /// time before this run's first frame).
  int matched = -1;
  FrameSeries series;          ///< frame `matched` as the panels draw it (empty when none)
  double max_magnitude = 0.0;  ///< largest field value of any frame (for axes fixed over runs)
};

}  // namespace apfm::plotter
