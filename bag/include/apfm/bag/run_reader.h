#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "apfm/bag/bag_info.h"
#include "apfm/bag/topic_choice.h"
#include "apfm/forces_file.h"
#include "apfm/run.h"

namespace apfm::bag {

/// What a caller may say about how to read a file (bags only; other files ignore it).
struct LoadOptions {
  TopicChoice topics;
  /// Keep a bag's scans in Run::scans as float32, as the LaserScans hold them, instead of in the
  /// frames as doubles: half the memory, for a caller that reads scans through Run::frameAt (the
  /// plotter). Recordings and forces files ignore it (their scans are doubles).
  bool compact_scans = false;
};

/// One kind of file the project reads as a run. `accepts` looks at the path (its first bytes,
/// whether it is a folder, never its name alone); `read` reads it. A new format is one reader
/// and one line in runReaders()'s table.
struct RunReader {
  const char* name;  ///< for messages and documentation ("rosbag2 sqlite3 bag")
  bool (*accepts)(const std::string& path);
  Run (*read)(const std::string& path, const LoadOptions& options, const ProgressFn& progress,
              const std::atomic<bool>* cancel);
  bool is_bag;  ///< a ROS 2 bag (fields not solved; inspect prints its topics)
};

/// The table, first match wins: our MCAP recording, a bag folder, a sqlite3 bag (or a
/// zstd-compressed bag file), a foreign MCAP bag, and last the JSON forces file or recording,
/// which takes everything else (so that its reader names what is wrong with a bad file).
const std::vector<RunReader>& runReaders();
/// The reader that takes `path`.
const RunReader& readerFor(const std::string& path);

/// THE entry point: looks at a file and returns its run, whatever the format. Every caller (the
/// plotter's loader, export and report, `apfm inspect`, `apfm resolve`) goes through it. A bag's
/// frames carry scans, times and poses but no fields (see readBagRun). Throws apfm::Error, one
/// line naming the file; "<path>: cancelled" when `cancel` becomes true.
Run loadRun(const std::string& path, const LoadOptions& options = {},
            const ProgressFn& progress = {}, const std::atomic<bool>* cancel = nullptr);

/// When `path` is a ROS 2 bag (not one of our recordings): its topics and counts, read from its
/// index or summary where it has one; nullopt for any other file. Throws apfm::Error on a bag
/// that cannot be read. `warning` receives the damage line, if any.
std::optional<BagInfo> inspectBag(const std::string& path, std::string* warning = nullptr);

}  // namespace apfm::bag
