#include "apfm/bag/sqlite_bag_reader.h"

#include <sqlite3.h>
#include <zstd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include "apfm/error.h"

namespace apfm::bag {
namespace {

// A prepared statement that finalizes itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) {
    ok_ = sqlite3_prepare_v2(db, sql, -1, &s_, nullptr) == SQLITE_OK;
  }
  ~Statement() { sqlite3_finalize(s_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  bool ok() const { return ok_; }
  sqlite3_stmt* get() const { return s_; }

 private:
  sqlite3_stmt* s_ = nullptr;
  bool ok_ = false;
};

std::string text(sqlite3_stmt* s, int col) {
  const unsigned char* t = sqlite3_column_text(s, col);
  return t ? reinterpret_cast<const char*>(t) : "";
}

/// The database as an SQLite URI opened immutable: a bag is only read, and a read-only open of a
/// WAL-mode database would still leave -shm and -wal files beside the user's bag. (A WAL that a
/// crashed recorder never checkpointed is not read; rosbag2 checkpoints when it closes.)
std::string immutableUri(const std::string& path) {
  std::string uri = "file:";
  for (const char c : path) {
    if (c == '%' || c == '?' || c == '#') {
      static const char* kHex = "0123456789ABCDEF";
      uri += '%';
      uri += kHex[(static_cast<unsigned char>(c) >> 4) & 0xF];
      uri += kHex[static_cast<unsigned char>(c) & 0xF];
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}

/// "the file is truncated (N of its M bytes)" when the database header's page count (valid when
/// its change counter matches its version-valid-for number, SQLite's file format 1.3) says the
/// file is longer than it is; empty otherwise.
std::string truncation(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return {};
  const auto size = std::filesystem::file_size(path, error);
  if (error) return {};
  std::ifstream in(path, std::ios::binary);
  unsigned char header[100] = {};
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) return {};
  const auto be32 = [&header](int at) {
    return (std::uint32_t{header[at]} << 24) | (std::uint32_t{header[at + 1]} << 16) |
           (std::uint32_t{header[at + 2]} << 8) | std::uint32_t{header[at + 3]};
  };
  const std::uint32_t raw_page = (std::uint32_t{header[16]} << 8) | header[17];
  const std::uint64_t page = raw_page == 1 ? 65536 : raw_page;
  const std::uint64_t pages = be32(28);
  if (page < 512 || pages == 0 || be32(24) != be32(92)) return {};
  const std::uint64_t expected = page * pages;
  if (size >= expected) return {};
  return "the file is truncated (" + std::to_string(size) + " of its " + std::to_string(expected) +
         " bytes)";
}

}  // namespace

std::string SqliteBagReader::sqliteError() const {
  std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
  return truncated_.empty() ? why : why + ", " + truncated_;
}

SqliteBagReader::SqliteBagReader(const std::string& path, const std::string& name,
                                 bool zstd_messages)
    : name_(name), truncated_(truncation(path)), zstd_messages_(zstd_messages) {
  info_.storage = "sqlite3";
  info_.files = {name};
  if (sqlite3_open_v2(immutableUri(path).c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI,
                      nullptr) != SQLITE_OK) {
    const std::string why = sqliteError();
    sqlite3_close(db_);
    db_ = nullptr;
    throw Error(name_ + ": cannot open the sqlite3 database: " + why);
  }
  // No value sqlite makes (a stored blob, or one a view or generated column computes, such as
  // zeroblob(999000000)) may be longer than a message is believed to be.
  sqlite3_limit(db_, SQLITE_LIMIT_LENGTH, static_cast<int>(kMaxDecompressedBytes));
  try {
    readInfo();
  } catch (...) {
    sqlite3_close(db_);
    db_ = nullptr;
    throw;
  }
}

SqliteBagReader::~SqliteBagReader() { sqlite3_close(db_); }

void SqliteBagReader::readInfo() {
  {
    Statement tables(db_, "SELECT name FROM sqlite_master WHERE type='table'");
    if (!tables.ok()) {
      throw Error(name_ + ": not a rosbag2 database (" + sqliteError() + ")");
    }
    bool has_topics = false, has_messages = false, has_schema = false, has_definitions = false;
    int rc;
    while ((rc = sqlite3_step(tables.get())) == SQLITE_ROW) {
      const std::string t = text(tables.get(), 0);
      has_topics |= t == "topics";
      has_messages |= t == "messages";
      has_schema |= t == "schema";
      has_definitions |= t == "message_definitions";
    }
    if (rc != SQLITE_DONE) {
      throw Error(name_ + ": the database is damaged (" + sqliteError() + ")");
    }
    if (!has_topics || !has_messages) {
      throw Error(name_ + ": not a rosbag2 database (no `topics` and `messages` tables)");
    }
    if (has_schema) {
      Statement v(db_, "SELECT schema_version FROM schema");
      schema_version_ = v.ok() && sqlite3_step(v.get()) == SQLITE_ROW
                            ? sqlite3_column_int(v.get(), 0)
                            : (has_definitions ? 4 : 3);
    } else {
      // rosbag2's own inference: version 2 added offered_qos_profiles to topics.
      Statement q(db_, "SELECT offered_qos_profiles FROM topics LIMIT 0");
      schema_version_ = q.ok() ? 2 : 1;
    }
  }
  std::unordered_map<long long, std::size_t> index;
  {
    Statement topics(db_, "SELECT id, name, type FROM topics ORDER BY id");
    if (!topics.ok()) throw Error(name_ + ": topics table: " + sqliteError());
    int rc;
    while ((rc = sqlite3_step(topics.get())) == SQLITE_ROW) {
      const long long id = sqlite3_column_int64(topics.get(), 0);
      index[id] = info_.topics.size();
      topic_ids_.push_back(id);
      info_.topics.push_back(TopicInfo{text(topics.get(), 1), text(topics.get(), 2), 0});
    }
    if (rc != SQLITE_DONE) {
      throw Error(name_ + ": the topics table is damaged (" + sqliteError() + ")");
    }
  }
  // Counted row by row (not GROUP BY) so that a damaged file is counted up to the damage.
  Statement rows(db_, "SELECT id, topic_id, timestamp FROM messages");
  if (!rows.ok()) throw Error(name_ + ": messages table: " + sqliteError());
  int rc;
  long long last_id = 0;
  while ((rc = sqlite3_step(rows.get())) == SQLITE_ROW) {
    last_id = sqlite3_column_int64(rows.get(), 0);
    const auto it = index.find(sqlite3_column_int64(rows.get(), 1));
    if (it == index.end()) continue;
    const std::int64_t t = sqlite3_column_int64(rows.get(), 2);
    if (info_.messages == 0 || t < info_.start_time_ns) info_.start_time_ns = t;
    if (info_.messages == 0 || t > info_.end_time_ns) info_.end_time_ns = t;
    ++info_.messages;
    ++info_.topics[it->second].count;
  }
  if (rc != SQLITE_DONE) {
    damage_.push_back(name_ + ": message " + std::to_string(last_id + 1) + ": unreadable (" +
                      sqliteError() + "); the messages after it skipped");
  }
}

void SqliteBagReader::readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                                   const ProgressFn& progress, const std::atomic<bool>* cancel) {
  std::unordered_map<long long, std::size_t> index;
  for (std::size_t i = 0; i < topic_ids_.size(); ++i) {
    if (i < wanted.size() && wanted[i]) index[topic_ids_[i]] = i;
  }
  if (index.empty()) return;
  // Row order is the order rosbag2 wrote (arrival order); no ORDER BY, so that a damaged index
  // cannot hide the rows before the damage.
  Statement rows(db_, "SELECT id, topic_id, timestamp, data FROM messages");
  if (!rows.ok()) throw Error(name_ + ": messages table: " + sqliteError());
  std::uint64_t done = 0;
  const std::uint64_t total = std::max<std::uint64_t>(info_.messages, 1);
  long long last_id = 0;
  int rc;
  while ((rc = sqlite3_step(rows.get())) == SQLITE_ROW) {
    sqlite3_stmt* s = rows.get();
    last_id = sqlite3_column_int64(s, 0);
    ++done;
    if ((done & 1023) == 0) {
      if (cancel && cancel->load()) throw Error(name_ + ": cancelled");
      if (progress) progress(static_cast<double>(done) / static_cast<double>(total));
    }
    const auto it = index.find(sqlite3_column_int64(s, 1));
    if (it == index.end()) continue;
    const auto* blob = static_cast<const std::byte*>(sqlite3_column_blob(s, 3));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(s, 3));
    std::span<const std::byte> data(blob, blob ? size : 0);
    if (zstd_messages_) {
      const unsigned long long n = ZSTD_getFrameContentSize(data.data(), data.size());
      if (n == ZSTD_CONTENTSIZE_ERROR || n == ZSTD_CONTENTSIZE_UNKNOWN) {
        damage_.push_back(name_ + ": message " + std::to_string(last_id) +
                          ": not a zstd frame of known size; skipped");
        continue;
      }
      // A LaserScan is a few kB, an image MBs: a frame that claims more is a bomb.
      if (!believableSize(n, data.size())) {
        damage_.push_back(name_ + ": message " + std::to_string(last_id) + ": claims " +
                          std::to_string(n) + " bytes decompressed, more than is believable (" +
                          std::to_string(kMaxDecompressedBytes >> 20) + " MiB at most, " +
                          std::to_string(kMaxCompressionRatio) + " times its size); skipped");
        continue;
      }
      buffer_.resize(static_cast<std::size_t>(n));
      const std::size_t got =
          ZSTD_decompress(buffer_.data(), buffer_.size(), data.data(), data.size());
      if (ZSTD_isError(got) || got != n) {
        damage_.push_back(name_ + ": message " + std::to_string(last_id) +
                          ": does not decompress; skipped");
        continue;
      }
      data = std::span<const std::byte>(buffer_.data(), buffer_.size());
    }
    fn(BagMessage{it->second, sqlite3_column_int64(s, 2), static_cast<std::uint64_t>(last_id),
                  data});
  }
  if (rc != SQLITE_DONE) {
    damage_.push_back(name_ + ": message " + std::to_string(last_id + 1) + ": unreadable (" +
                      sqliteError() + "); the messages after it skipped");
  }
}

}  // namespace apfm::bag
