#pragma once

#include <memory>
#include <string>

#include "apfm/bag/message_source.h"

namespace apfm::bag {

/// What a path holds, told by its first bytes (never by its name), or a folder.
enum class Storage {
  kUnknown,
  kFolder,  ///< a directory: a rosbag2 bag folder
  kMcap,    ///< starts with the MCAP magic
  kSqlite,  ///< starts with "SQLite format 3\0"
  kZstd,    ///< a zstd frame: a file of a bag compressed in FILE mode
};

Storage detectStorage(const std::string& path);

/// Opens a bag at `path`: a folder (metadata.yaml and its files), a `.db3`, an `.mcap`, or
/// either compressed whole with zstd. Throws apfm::Error naming the file when it is none of
/// these or cannot be read.
std::unique_ptr<MessageSource> openBag(const std::string& path);

/// Opens one storage file of a bag; `zstd_messages` when its messages are compressed one by one
/// (compression mode MESSAGE).
std::unique_ptr<MessageSource> openStorageFile(const std::string& path, bool zstd_messages);

}  // namespace apfm::bag
