#pragma once

#include <optional>
#include <string>

#include "apfm/parameters.h"
#include "apfm/run.h"
#include "apfm/sim/room.h"

namespace apfm::plotter {

/// How a recorded run ended, in the words of `apfm simulate`'s summary (formats.md): its status,
/// steps (frames), path length and minimum clearance, measured again from the recording so that
/// a report can tabulate any run it opens.
struct RunOutcome {
  std::string status;  ///< the recording's status word; empty when the file says none
  int steps = 0;       ///< frames
  /// Metres along the recorded poses and on to the final pose (a collision's contact point);
  /// none without poses.
  std::optional<double> path_length_m;
  /// The smallest gap between the robot's footprint (the run's robot model) and any shape of the
  /// recorded room while it drives from pose to pose, as the navigation loop measures it (clamped
  /// at 0); none without a room or poses.
  std::optional<double> min_clearance_m;
  /// Distance from the final pose to the room's goal point; none without one.
  std::optional<double> to_goal_m;
};

/// The room a recording was made in (meta.room), none when it has none or one that does not
/// read (the room panel says why).
std::optional<apfm::sim::Room> recordedRoom(const apfm::Run& run);

/// Measures `run`, recorded with `params` (the run's own, or the defaults).
RunOutcome runOutcome(const apfm::Run& run, const apfm::Parameters& params);

}  // namespace apfm::plotter
