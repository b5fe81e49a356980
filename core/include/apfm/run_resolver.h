#pragma once

#include <optional>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/run.h"

namespace apfm {

/// Re-solves every frame of a run that has its scan with `params` (what-if on recorded scans):
/// fields, obstacles and safe direction are recomputed; time and pose are kept. Frames without a
/// scan keep what was recorded. The result carries `params` in its meta. Throws apfm::Error when
/// no frame has a scan.
Run resolveRun(const Run& run, const Parameters& params, const std::string& source);

/// The one definition of a frame's safe direction (degrees, robot frame, wrapped into
/// (-180, 180]): its `safe_angle_deg`, or for a file of the paper's node (which has none) the
/// angle of the smallest `total` chosen by the spec's tie rule (selectSafeBeam: near-equal totals
/// tie, then the angle closest to `goal_deg`, then the first). Nothing for an empty `total`.
std::optional<double> recordedSafeAngleDeg(const Frame& frame, double goal_deg = 0.0);

/// Indices of the frames whose safe direction differs (by more than 1e-6 deg) between two runs
/// of the same scans; ties in files without a recorded direction break towards `goal_deg`.
std::vector<std::size_t> changedSafeDirections(const Run& a, const Run& b, double goal_deg = 0.0);

}  // namespace apfm
