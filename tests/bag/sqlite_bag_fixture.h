#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace apfm::bag::test {

/// One message of a fixture bag.
struct FixtureMessage {
  int topic_id;
  std::int64_t timestamp_ns;
  std::vector<std::byte> data;
};
struct FixtureTopic {
  int id;
  std::string name, type;
};

/// Writes a rosbag2 sqlite3 file with the tables of db schema `version` (1 to 4) as rosbag2's
/// releases created them, through sqlite3's C API; `zstd_messages` compresses each message's
/// data (compression mode MESSAGE). Throws std::runtime_error.
void writeSqliteBag(const std::string& path, int version, const std::vector<FixtureTopic>& topics,
                    const std::vector<FixtureMessage>& messages, bool zstd_messages = false);

/// Compresses a whole file with zstd (compression mode FILE) into `out`.
void zstdFile(const std::string& in, const std::string& out);

}  // namespace apfm::bag::test
