#pragma once

#include <optional>
#include <string>

#include "apfm/forces_file.h"

namespace apfm {

/// readForcesFile's fast path, public so that tests and benchmarks can tell it was taken (simdjson
/// On-Demand, the file read straight into simdjson's padded buffer). It returns the Run the DOM
/// reader would return, or nullopt when it cannot vouch for the file: bad syntax, a wrong type, a
/// missing or unknown key, escapes in keys, anything deeper than it walks. It never reports errors
/// itself: the DOM reader then gives the same answer or the precise message. Throws apfm::Error
/// "<path>: cancelled" when `cancel` becomes true.
std::optional<Run> readForcesFileFast(const std::string& path, const ProgressFn& progress,
                                      const std::atomic<bool>* cancel);

}  // namespace apfm
