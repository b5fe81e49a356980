#include "apfm/bag/run_reader.h"

#include <filesystem>
#include <string_view>
#include <utility>

#include "apfm/bag/bag_run.h"
#include "apfm/bag/mcap_reader.h"
#include "apfm/bag/mcap_recording.h"
#include "apfm/bag/storage.h"
#include "apfm/error.h"
#include "apfm/fifo_notice.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"
#include "apfm/recording_bounds.h"

namespace apfm::bag {
namespace {

bool isFolderBag(const std::string& path) {
  return detectStorage(path) == Storage::kFolder ||
         (std::filesystem::path(path).filename() == "metadata.yaml" &&
          std::filesystem::is_regular_file(path));
}

bool isSqliteBag(const std::string& path) {
  const Storage s = detectStorage(path);
  return s == Storage::kSqlite || s == Storage::kZstd;
}

bool isMcap(const std::string& path) { return detectStorage(path) == Storage::kMcap; }

bool isOurRecording(const std::string& path) {
  if (!isMcap(path)) return false;
  try {
    const McapReader mcap(path);
    return isMcapRecording(mcap);
  } catch (const Error&) {
    return false;  // the foreign-bag reader gives the message
  }
}

bool isForeignMcap(const std::string& path) { return isMcap(path) && !isOurRecording(path); }

bool anyFile(const std::string&) { return true; }

Run readBag(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
            const std::atomic<bool>* cancel) {
  const auto bag = openBag(path);
  return readBagRun(*bag, options.topics, path, progress, cancel, options.compact_scans);
}

Run readRecording(const std::string& path, const LoadOptions&, const ProgressFn& progress,
                  const std::atomic<bool>* cancel) {
  McapReader mcap(path);
  return readMcapRecording(mcap, path, progress, cancel);
}

Run readJson(const std::string& path, const LoadOptions&, const ProgressFn& progress,
             const std::atomic<bool>* cancel) {
  if (!FifoNotice::isStream(path)) return readForcesFile(path, progress, cancel);
  // A FIFO (or a device) can be read once, front to back: a JSON recording can, a bag cannot
  // (its readers seek), and its bytes cannot be peeked at first without taking them.
  const std::string text = readTextFile(path, kMaxForcesFileBytes);
  for (const auto& [magic, kind] : {std::pair<std::string_view, const char*>{"\x89MCAP", "an MCAP"},
                                    {std::string_view("SQLite format 3\0", 16), "a sqlite3"},
                                    {"\x28\xb5\x2f\xfd", "a zstd-compressed"}}) {
    if (std::string_view(text).starts_with(magic)) {
      throw Error(path + ": " + kind +
                  " bag through a FIFO: a bag is read by seeking, so it must be a regular file "
                  "(save it to one first)");
    }
  }
  return runFromJson(parseJsonText(text, path), path);
}

}  // namespace

const std::vector<RunReader>& runReaders() {
  static const std::vector<RunReader> table = {
      {"MCAP recording of ours", isOurRecording, readRecording, false},
      {"rosbag2 bag folder", isFolderBag, readBag, true},
      {"rosbag2 sqlite3 bag", isSqliteBag, readBag, true},
      {"MCAP bag", isForeignMcap, readBag, true},
      {"forces file or recording (JSON)", anyFile, readJson, false},
  };
  return table;
}

const RunReader& readerFor(const std::string& path) {
  for (const RunReader& r : runReaders()) {
    if (r.accepts(path)) return r;
  }
  return runReaders().back();
}

Run loadRun(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
            const std::atomic<bool>* cancel) {
  return readerFor(path).read(path, options, progress, cancel);
}

std::optional<BagInfo> inspectBag(const std::string& path, std::string* warning) {
  if (!readerFor(path).is_bag) return std::nullopt;
  const auto bag = openBag(path);
  BagInfo info = bag->info();
  if (warning) *warning = damageWarning(bag->damage());
  return info;
}

}  // namespace apfm::bag
