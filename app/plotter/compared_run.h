#pragma once

#include <QColor>
#include <QString>
#include <memory>

#include "apfm/parameters.h"
#include "apfm/planner.h"
#include "apfm/run.h"
#include "frame_series.h"
#include "run_facts.h"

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
  /// Every frame's facts (the Series panel's lines), measured as the run was added.
  RunFacts facts;
  /// Solves the frames that have a scan but no fields (a compared bag's) as they are matched;
  /// null when `params` are invalid. Shared, so that a ComparedRun can be copied.
  std::shared_ptr<const apfm::Planner> planner;
};

}  // namespace apfm::plotter
