#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "apfm/parameters.h"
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

/// What writeResolvedRecording did.
struct ResolvedRecording {
  std::size_t frames = 0;
  std::vector<std::size_t> changed_safe_direction;  ///< as changedSafeDirections counts them
  std::vector<std::string> warnings;                ///< resolveRun's
};

/// Writes resolveRun(run, params, source) to `path` as writeRecording would, and compares it
/// with `run` (changedSafeDirections, with `shown` for the frames that record no safe
/// direction: a bag's are compared with what `shown` solves them to). An MCAP recording is streamed
/// a chunk at a time: each thread (one a core) solves a chunk's frames, encodes them from the
/// planner's solutions, compresses the chunk (zstd level -3) and takes its CRCs, and this thread
/// writes the chunks in order, so a one-hour bag is never held solved (its three fields are ten
/// times its scans); its messages are those of writeMcapRecording(resolveRun(...)). A JSON
/// recording is written whole. Throws apfm::Error as resolveRun and writeRecording do; nothing is
/// written then.
ResolvedRecording writeResolvedRecording(const std::string& path, const Run& run,
                                         const Parameters& params, const std::string& source,
                                         const Parameters* shown = nullptr);

}  // namespace apfm::bag
