#include "apfm/bag/run_reader.h"

#include <filesystem>
#include <fstream>
#include <string>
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

/// Whether the JSON reader's failure `what` on `path` means the file is no run at all (not JSON,
/// not an object, no "forces"), rather than a run with a fault somewhere inside.
bool isNoRun(const std::string& path, const std::string& what) {
  if (what.ends_with("missing key 'forces'")) return true;
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) return true;
  // Missing, unreadable or no regular file (a FIFO would block): the reader's message says so.
  if (!std::filesystem::is_regular_file(path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  char head[4096];
  in.read(head, sizeof head);
  std::string_view text(head, static_cast<std::size_t>(in.gcount()));
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] != '{';
}

/// "MCAP recording of ours, rosbag2 bag folder, ... or forces file or recording (JSON)": the
/// names of runReaders(), so the list cannot miss a reader.
std::string readerKinds() {
  std::string out;
  const auto& table = runReaders();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (i > 0) out += i + 1 == table.size() ? " or " : ", ";
    out += table[i].name;
  }
  return out;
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
  const RunReader& reader = readerFor(path);
  if (&reader != &runReaders().back()) return reader.read(path, options, progress, cancel);
  try {
    return reader.read(path, options, progress, cancel);
  } catch (const Error& e) {
    if (!isNoRun(path, e.what())) throw;
    throw Error(std::string(e.what()) + "; not a run: the readers take a " + readerKinds());
  }
}

std::optional<BagInfo> inspectBag(const std::string& path, std::string* warning) {
  if (!readerFor(path).is_bag) return std::nullopt;
  const auto bag = openBag(path);
  BagInfo info = bag->info();
  if (warning) *warning = damageWarning(bag->damage());
  return info;
}

}  // namespace apfm::bag
