#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/planner.h"
#include "apfm/run.h"
#include "maybe_double.h"

namespace apfm::plotter {

/// What the Series panel and series.csv show of one frame, and what the run's extents are made of.
/// One is kept for every frame of a run (a live one grows for hours): its optional values are
/// MaybeDouble, 8 bytes each, so a frame's facts are 104 bytes rather than 160.
struct FrameFacts {
  int frame = 0;
  int obstacles = 0;
  bool has_pose = false;
  MaybeDouble time_s;
  MaybeDouble safe_angle_deg;  ///< robot frame, RunModel's one definition
  MaybeDouble min_range_m;     ///< nearest return of the scan (none without a scan)
  /// Farthest finite return of the scan, capped at the range (metres); none without a scan.
  MaybeDouble far_range_m;
  double repulsive_peak = 0.0;  ///< largest repulsive value of the frame
  double field_peak = 0.0;      ///< largest finite value of any of its three fields
  /// Gap (m) between the robot's footprint (its model's: a disc of robot_width, or a polygon
  /// such as the Jackal's, at the frame's heading) and the nearest shape of the recording's room
  /// at the frame's pose (and time, for moving obstacles); none without a room or a pose.
  MaybeDouble clearance_m;
  /// How fast the safe direction turns from the previous frame: degrees per second, or per
  /// frame for runs without times (see RunFacts::rate_per_second); none on frame 0.
  MaybeDouble safe_rate;
  /// The method's own values at this frame (an exec planner's "debug", a baseline's), by name.
  std::vector<std::pair<std::string, double>> debug;
};

/// A whole run's facts, frame by frame.
struct RunFacts {
  std::vector<FrameFacts> frames;
  bool has_room = false;
  bool rate_per_second = false;  ///< the run has times; else safe_rate is per frame
};

/// How the facts of a run are measured. Frames with a scan but no fields (a ROS 2 bag's) are
/// solved with `planner`, as RunModel shows them; without one they have no fields, no safe
/// direction and no peaks. The planner is only read (Planner::solveInto is const), so several
/// threads may share it.
struct FactsOptions {
  const apfm::Planner* planner = nullptr;
  /// Called now and then with the fraction done (0 to 1), on the measuring thread.
  std::function<void(double)> progress;
  /// Stops the measuring early when it becomes true (the facts are then incomplete).
  const std::atomic<bool>* cancel = nullptr;
};

/// Computes the facts of `run` made with `params` (the run's, or the defaults when
/// `params_from_run` is false) with the same conversion the panels use (makeFrameSeries).
RunFacts runFacts(const apfm::Run& run, const apfm::Parameters& params, bool params_from_run,
                  const FactsOptions& options = {});
/// Adds the facts of the frames of `run` past the ones `facts` has (a live run that grew).
void extendRunFacts(RunFacts& facts, const apfm::Run& run, const apfm::Parameters& params,
                    bool params_from_run, const FactsOptions& options = {});
/// Measures frame `index` again (it was replaced, e.g. re-solved), and the turn rate of the
/// frame after it.
void refreshFrameFacts(RunFacts& facts, const apfm::Run& run, std::size_t index,
                       const apfm::Parameters& params, bool params_from_run,
                       const FactsOptions& options = {});

}  // namespace apfm::plotter
