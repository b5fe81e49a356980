#pragma once

#include <cstdint>
#include <string>

#include "apfm/bench/room_scans.h"

namespace apfm::bench {

/// A forces file as the paper's ROS 2 node writes it (formats.md, "Forces file"): `forces`
/// (repulsive, attractive, total as {angle, magnitude}, angles as whole degrees -179..180) and
/// `lidar` (no return written as range_max), pretty-printed with four spaces, no `meta`. The
/// scans are makeRoomScans' and the fields the planner's with default parameters. 300 scans of
/// 360 beams give the 53 MB file. Returns the text.
/// `options` change the scans (makeSyntheticScans): more beams, a narrower field of view,
/// uniform random ranges.
std::string paperForcesText(std::size_t scans, std::uint64_t seed = 1,
                            const SyntheticScanOptions& options = {});

/// Writes paperForcesText atomically to `path`; returns its size in bytes. Throws apfm::Error.
std::size_t writePaperForcesFile(const std::string& path, std::size_t scans, std::uint64_t seed = 1,
                                 const SyntheticScanOptions& options = {});

}  // namespace apfm::bench
