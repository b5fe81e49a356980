#pragma once

#include <optional>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/run.h"

namespace apfm::plotter {

/// What the Series panel and series.csv show of one frame.
struct FrameFacts {
  int frame = 0;
  std::optional<double> time_s;
  std::optional<double> safe_angle_deg;  ///< robot frame, RunModel's one definition
  std::optional<double> min_range_m;     ///< nearest return of the scan (none without a scan)
  int obstacles = 0;
  double repulsive_peak = 0.0;  ///< largest repulsive value of the frame
  /// Gap (m) between the robot's footprint (its model's: a disc of robot_width, or a polygon
  /// such as the Jackal's, at the frame's heading) and the nearest shape of the recording's room
  /// at the frame's pose (and time, for moving obstacles); none without a room or a pose.
  std::optional<double> clearance_m;
  /// How fast the safe direction turns from the previous frame: degrees per second, or per
  /// frame for runs without times (see RunFacts::rate_per_second); none on frame 0.
  std::optional<double> safe_rate;
};

/// A whole run's facts, frame by frame.
struct RunFacts {
  std::vector<FrameFacts> frames;
  bool has_room = false;
  bool rate_per_second = false;  ///< the run has times; else safe_rate is per frame
};

/// Computes the facts of `run` made with `params` (the run's, or the defaults when
/// `params_from_run` is false) with the same conversion the panels use (makeFrameSeries).
RunFacts runFacts(const apfm::Run& run, const apfm::Parameters& params, bool params_from_run);
/// Adds the facts of the frames of `run` past the ones `facts` has (a live run that grew).
void extendRunFacts(RunFacts& facts, const apfm::Run& run, const apfm::Parameters& params,
                    bool params_from_run);

}  // namespace apfm::plotter
