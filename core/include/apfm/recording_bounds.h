#pragma once

#include <cstddef>

namespace apfm {

/// Forces files (JSON recordings) are read up to this size (both readers) and written up to it:
/// writeForcesFile refuses a larger text before its file is made (MCAP has no such bound).
inline constexpr std::size_t kMaxForcesFileBytes = std::size_t{1} << 30;
/// The fewest bytes a beam costs in a solved JSON recording (three force samples and a LiDAR
/// sample): a run whose beams times this exceed kMaxForcesFileBytes is refused unsolved.
inline constexpr std::size_t kMinJsonBytesPerBeam = 100;

}  // namespace apfm
