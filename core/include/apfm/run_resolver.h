#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/run.h"

namespace apfm {

class MethodPlanner;
class Planner;
struct PlannerRequest;
struct Solution;

/// What a what-if on a run starts from (`apfm resolve`, `apfm.resolve`): the run's own parameters
/// when it is a recording that has them, else the defaults (the paper's Table 2); and for a run
/// without a meta (a bag, whose scans say their sensor's range) the range_max of its first
/// frame's scan, which beats a parameters file as `apfm fields` takes a scan file's.
struct ResolveBase {
  Parameters parameters;
  std::optional<double> sensor_range_m;
};
ResolveBase resolveBase(const Run& run);

/// `frame` solved again from its scan (which it must have) by `planner`: fields, obstacles and
/// safe direction from the solution, time and pose kept. `solution` is the planner's buffer,
/// which a caller solving frame after frame reuses.
Frame resolveFrame(const Frame& frame, const Planner& planner, Solution& solution);

/// The request the navigation loop would have made at frame `index` of `run` (`frame` is that
/// frame, with its scan), for a method re-deciding a recording: step `index`, the frame's time
/// (or index * step_time) and pose (the origin when it has none), the goal point of the
/// recording's room (meta.room.goal) and its direction from the pose, or without one the robot
/// frame's `params.goal_deg` (as `apfm fields` and the fields' methods take it). The speeds are
/// the motion the robot had when the scan was taken, as the recording tells it: at rest at frame
/// 0; the previous frame's command (v, w) when it recorded one (a DWA or exec run); the run's
/// `speed` and no turn after a frame with a safe direction (what the loop drives after a
/// heading); otherwise the motion between the two frames' poses over their times (a bag's
/// odometry), at rest without them. `params` must outlive the request.
PlannerRequest recordedRequest(const Run& run, std::size_t index, const Frame& frame,
                               const Parameters& params);
/// `frame` decided again by `method` for `request` (recordedRequest's): the command's fields
/// when it has some, its safe direction or its velocity (clamped to the robot's limits), its
/// debug values; time and pose kept. Throws apfm::Error "frame K: ..." when the method fails.
Frame redecideFrame(const Frame& frame, const PlannerRequest& request, MethodPlanner& method);
/// Frame `index` of `run` (which has its scan) re-solved by the method `params` names, alone:
/// a fields' method solves the scan; another decides it as recordedRequest says, with a method
/// made for this frame (no state from earlier frames; an exec planner is refused, as it is one
/// process a run). The plotter's what-if shows it until the whole run is re-solved.
Frame resolveRunFrame(const Run& run, std::size_t index, const Parameters& params);

/// Re-solves every frame of a run that has its scan with `params` (what-if on recorded scans):
/// fields, obstacles and safe direction are recomputed; time and pose are kept. A method without
/// fields of its own (DWA, VFH+, Follow the Gap, exec:) re-decides the frames in order, one
/// instance for the run (an exec planner one process), each frame from recordedRequest, and
/// writes what it answers (redecideFrame). Frames without a scan keep what was recorded. The
/// result carries `params` in its meta. Throws apfm::Error when no frame has a scan.
Run resolveRun(const Run& run, const Parameters& params, const std::string& source);

/// What resolveFrames did.
struct ResolvedFrames {
  std::size_t solved = 0;  ///< frames that had a scan and were solved
  /// resolveRun's warnings ("<source>: N frames have no scan and keep their recorded fields").
  std::vector<std::string> warnings;
};

/// What resolveRun does, frame by frame, without holding the result: each frame of `run`,
/// re-solved as resolveRun makes it, goes to `sink(index, frame)` in frame order on the calling
/// thread, so a long bag streams into its recording. The frames are solved ahead on `threads`
/// threads (0: one per core; a short run gets fewer), at most a few hundred frames ahead of
/// `sink`. An exception from the planner or from `sink` stops every thread and reaches the
/// caller. A method without fields decides the frames in order on the calling thread. Throws
/// apfm::Error, before any frame is solved, for invalid parameters and for a run without scans
/// ("<source>: has no scans to re-solve ...").
ResolvedFrames resolveFrames(const Run& run, const Parameters& params, const std::string& source,
                             const std::function<void(std::size_t, Frame&&)>& sink,
                             unsigned threads = 0);

/// What resolveFrames checks and says around its pass, for passes of their own that solve a
/// run's frames as it does (bag::writeResolvedRecording): throws apfm::Error "<source>: has no
/// scans to re-solve ..." for a run without a scan ...
void requireScans(const Run& run, const std::string& source);
/// ... and the warnings of a pass that solved `solved` of the run's frames (the others keep
/// their recorded fields).
std::vector<std::string> resolveWarnings(const Run& run, std::size_t solved,
                                         const std::string& source);
/// The threads resolveFrames solves `frames` frames on, given `threads` (0: one per core): a
/// short run gets fewer, as a thread costs more than a few hundred frames save.
std::size_t resolveThreads(std::size_t frames, unsigned threads = 0);

/// The one definition of a frame's safe direction (degrees, robot frame, wrapped into
/// (-180, 180]): its `safe_angle_deg`, or for a file of the paper's node (which has none) the
/// angle of the smallest `total` chosen by the spec's tie rule (selectSafeBeam: near-equal totals
/// tie, then the angle closest to `goal_deg`, then the first). Nothing for an empty `total`.
std::optional<double> recordedSafeAngleDeg(const Frame& frame, double goal_deg = 0.0);

/// Indices of the frames whose safe direction differs (by more than 1e-6 deg) between two runs
/// of the same scans; ties in files without a recorded direction break towards `goal_deg`.
std::vector<std::size_t> changedSafeDirections(const Run& a, const Run& b, double goal_deg = 0.0);
/// The same, where frame i of `a`, when it records no direction (a bag's), is compared with
/// `unrecorded(i)` instead (none: no direction, so it counts as changed where `b` has one).
std::vector<std::size_t> changedSafeDirections(
    const Run& a, const Run& b, double goal_deg,
    const std::function<std::optional<double>(std::size_t)>& unrecorded);
/// The same with the direction `shown` solves such a frame's scan to: what the plotter shows for
/// it, and what `b` would have with the same parameters (when `b` carries `shown` in its meta,
/// its own directions are those, and nothing is solved again). Without `shown` such a frame
/// counts as changed.
std::vector<std::size_t> changedSafeDirections(const Run& a, const Run& b, double goal_deg,
                                               const Parameters* shown);
/// Whether two safe directions (degrees; none: no direction) differ, as changedSafeDirections
/// counts it.
bool safeDirectionsDiffer(std::optional<double> a_deg, std::optional<double> b_deg);
/// Whether two frames' velocity commands differ (one has one and the other not, or v or w differ
/// by more than 1e-9): changedSafeDirections counts such a frame as changed too, since a
/// velocity method's frames have no safe direction.
bool commandsDiffer(const Frame& a, const Frame& b);

}  // namespace apfm
