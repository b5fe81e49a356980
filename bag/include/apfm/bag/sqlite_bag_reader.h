#pragma once

#include <string>
#include <vector>

#include "apfm/bag/message_source.h"

struct sqlite3;

namespace apfm::bag {

/// Reads one rosbag2 sqlite3 file (read-only) of any db schema rosbag2 has written: versions 1
/// and 2 (no `schema` table; 2 adds `offered_qos_profiles`), 3 (`schema`, `metadata`) and 4
/// (`message_definitions`, `type_description_hash`). Only the columns every version has are
/// read. With `zstd_messages` each row's data is a zstd frame (compression mode MESSAGE).
/// Rows the database cannot give (a truncated or damaged file) end the read with one entry in
/// damage() naming the message number; what came before is kept.
class SqliteBagReader : public MessageSource {
 public:
  /// Opens `path`; `name` is what messages call it (the path, or the compressed file it came
  /// from). Throws apfm::Error when it is not a readable rosbag2 database.
  SqliteBagReader(const std::string& path, const std::string& name, bool zstd_messages);
  ~SqliteBagReader() override;
  SqliteBagReader(const SqliteBagReader&) = delete;
  SqliteBagReader& operator=(const SqliteBagReader&) = delete;

  const BagInfo& info() const override { return info_; }
  void readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                    const ProgressFn& progress, const std::atomic<bool>* cancel) override;
  /// The db schema version: 1 to 4 (1 or 2 inferred as rosbag2 infers them).
  int schemaVersion() const { return schema_version_; }

 private:
  void readInfo();
  /// sqlite's message for the last failure, and ", the file is truncated (...)" when the file
  /// is shorter than its header says.
  std::string sqliteError() const;

  std::string name_;
  std::string truncated_;  ///< "the file is truncated (N of its M bytes)", or empty
  sqlite3* db_ = nullptr;
  bool zstd_messages_ = false;
  int schema_version_ = 0;
  BagInfo info_;
  std::vector<long long> topic_ids_;  // the topics table's id of each BagInfo topic
  std::vector<std::byte> buffer_;
};

}  // namespace apfm::bag
