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

}  // namespace apfm::bench
