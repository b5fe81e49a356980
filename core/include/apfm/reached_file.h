#pragma once

#include <cstddef>
#include <string>

namespace apfm {

/// readTextFile (json_file.h) of a file the program reached on its own (listed in another,
/// included): only a regular file, opened without blocking; anything else throws apfm::Error
/// "<path>: not a regular file (a FIFO, device or socket)". Over `max_bytes`: "... too large".
std::string readRegularFile(const std::string& path, std::size_t max_bytes);

}  // namespace apfm
