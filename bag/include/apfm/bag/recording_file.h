#pragma once

#include <string>

#include "apfm/run.h"

namespace apfm::bag {

/// The two ways a recording is written, chosen by the output's extension.
enum class RecordingFormat { kJson, kMcap };

/// `.json` or `.mcap` (any case); any other extension throws apfm::Error
/// "<path>: unknown recording format '<ext>' (want .json or .mcap)".
RecordingFormat recordingFormatFor(const std::string& path);

/// Writes `run` to `path` atomically in the format its extension names: the JSON recording
/// (compact, formats.md "Recording") or the MCAP recording (mcap_recording_writer.h). Throws
/// apfm::Error.
void writeRecording(const std::string& path, const Run& run);

}  // namespace apfm::bag
