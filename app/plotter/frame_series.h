#pragma once

#include <QList>
#include <QPointF>
#include <optional>
#include <vector>

#include "apfm/frame.h"
#include "apfm/obstacle.h"
#include "apfm/parameters.h"
#include "apfm/planner.h"

namespace apfm::plotter {

/// One frame in the shapes the panels draw: every series as points (x = angle in degrees wrapped
/// into (-180, 180] and sorted by it, y = the file's value, untouched), the obstacles and the safe
/// direction. Built once per frame switch so that every panel reads the same numbers.
struct FrameSeries {
  QList<QPointF> repulsive;
  QList<QPointF> attractive;
  QList<QPointF> total;
  QList<QPointF> ranges_m;  ///< (angle_deg, range_m) of the scan as read; NaN = no return
  /// Obstacles as the file gives them, or detected from the scan with the run's parameters.
  std::vector<apfm::Obstacle> obstacles;
  bool obstacles_from_file = false;
  /// Angular intervals (degrees, each within [-180, 180]) covered by obstacle beams; a run that
  /// wraps across +-180 is split in two.
  QList<QPointF> obstacle_intervals_deg;
  std::optional<double> safe_angle_deg;  ///< robot frame
  bool safe_angle_from_file = false;
  double max_magnitude = 0.0;  ///< largest value among the three fields (0 when empty)
};

/// Converts frame `frame` of a run made with `params` (parameters of the run, or the defaults).
FrameSeries makeFrameSeries(const apfm::Frame& frame, const apfm::Parameters& params);

/// The frame as the panels show it: makeFrameSeries of the frame, or, for a frame with a scan
/// but no fields (a ROS 2 bag's), of the frame solved from its scan with `planner` (when not
/// null), its time and pose kept and its obstacles marked as detected, not read.
FrameSeries shownFrameSeries(const apfm::Frame& frame, const apfm::Parameters& params,
                             const apfm::Planner* planner);

/// A field as points, wrapped and sorted as FrameSeries describes.
QList<QPointF> fieldPoints(const apfm::FieldSeries& field);

/// The range a scan's readings are cleaned against: the run's parameter when the run has
/// parameters, else the scan's own, else the default.
double effectiveRangeMax(const apfm::Frame& frame, const apfm::Parameters& params,
                         bool params_from_run);

}  // namespace apfm::plotter
