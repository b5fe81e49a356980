#include "apfm/bag/recording_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "apfm/bag/mcap_recording_writer.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/run_resolver.h"

namespace apfm::bag {

RecordingFormat recordingFormatFor(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json") return RecordingFormat::kJson;
  if (ext == ".mcap") return RecordingFormat::kMcap;
  throw Error(path + ": unknown recording format '" + ext + "' (want .json or .mcap)");
}

void writeRecording(const std::string& path, const Run& run) {
  switch (recordingFormatFor(path)) {
    case RecordingFormat::kJson:
      writeForcesFile(path, run);
      return;
    case RecordingFormat::kMcap:
      writeMcapRecording(path, run);
      return;
  }
}

ResolvedRecording writeResolvedRecording(const std::string& path, const Run& run,
                                         const Parameters& params, const std::string& source) {
  ResolvedRecording out;
  if (recordingFormatFor(path) == RecordingFormat::kJson) {
    const Run solved = resolveRun(run, params, source);
    writeRecording(path, solved);
    out.frames = solved.frames.size();
    out.changed_safe_direction = changedSafeDirections(run, solved);
    out.warnings = solved.warnings;
    return out;
  }
  RecordingMeta meta = run.meta.value_or(RecordingMeta{});
  meta.parameters = params;
  // A solved bag is hundreds of MB of messages at once: zstd's level 18 takes 45 s more than
  // level 1 on the one-hour bag, for 2 % (189.2 MB against 193.4 MB).
  McapWriter::Options options;
  options.zstd_level = 1;
  McapRecordingWriter writer(path, meta, mcapStartNs(run), options);
  out.warnings = resolveFrames(run, params, source, [&](std::size_t i, Frame&& frame) {
                   if (safeDirectionChanged(run.frames[i], frame)) {
                     out.changed_safe_direction.push_back(i);
                   }
                   writer.addFrame(frame);
                 }).warnings;
  writer.finish(meta);
  out.frames = run.frames.size();
  return out;
}

}  // namespace apfm::bag
