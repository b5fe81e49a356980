#pragma once

#include <cstdint>
#include <vector>

#include "apfm/parameters.h"
#include "apfm/scan.h"

namespace apfm::bench {

/// Synthetic scans of the paper's LiDAR (-179..180 deg by 1 deg, 360 beams) as a robot in a
/// room sees them: the walls of a rectangular room (4-10 m a side, robot anywhere inside, beyond
/// `params.range_max` = no return, NaN) with a few centimetres of noise, and 0 to
/// `max_obstacles` obstacles closer than `params.threshold`, each a run of 3-25 beams in its
/// own 30 deg sector so that scan k shows exactly its count. Scan k has k mod (max + 1)
/// obstacles, so any 13 consecutive scans cover every count. Deterministic for a seed.
std::vector<Scan> makeRoomScans(std::size_t count, std::uint64_t seed, const Parameters& params,
                                int max_obstacles = 12);

/// What a synthetic scan looks like beyond the paper's LiDAR (the heavy scans of the scrubbing
/// benchmark): `beams` beams over `fov_deg` degrees centred ahead (360: -180 + step .. 180 by
/// 360/beams, the paper's layout for 360 beams; less: -fov/2 .. fov/2 by fov/(beams - 1)), and
/// either makeRoomScans' rooms (the sectors and obstacle widths scaled with the beams) or every
/// range uniform in (0, range_max] (noise as a cheap sensor gives it: about 50 obstacles a scan
/// at 360 beams with the default threshold and range).
struct SyntheticScanOptions {
  std::size_t beams = 360;  ///< >= 60 for rooms (12 sectors of at least 5 beams)
  double fov_deg = 360.0;   ///< (0, 360]
  bool uniform_ranges = false;
  int max_obstacles = 12;
};

/// makeRoomScans for any layout; with the default options the very same scans.
std::vector<Scan> makeSyntheticScans(std::size_t count, std::uint64_t seed,
                                     const Parameters& params, const SyntheticScanOptions& options);

}  // namespace apfm::bench
