#include "apfm/bag/recording_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "apfm/bag/mcap_recording_writer.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"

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

}  // namespace apfm::bag
