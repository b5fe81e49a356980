#include "sqlite_bag_fixture.h"

#include <sqlite3.h>
#include <zstd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace apfm::bag::test {
namespace {

void exec(sqlite3* db, const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string what = err ? err : "?";
    sqlite3_free(err);
    throw std::runtime_error(sql + ": " + what);
  }
}

std::vector<std::byte> zstd(const std::vector<std::byte>& in) {
  std::vector<std::byte> out(ZSTD_compressBound(in.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3);
  if (ZSTD_isError(n)) throw std::runtime_error("zstd failed");
  out.resize(n);
  return out;
}

}  // namespace

void writeSqliteBag(const std::string& path, int version, const std::vector<FixtureTopic>& topics,
                    const std::vector<FixtureMessage>& messages, bool zstd_messages) {
  std::remove(path.c_str());
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) throw std::runtime_error("open " + path);
  // The tables each schema version has (rosbag2_storage_default_plugins' sqlite_storage).
  std::string topics_table =
      "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
      "serialization_format TEXT NOT NULL";
  if (version >= 2) topics_table += ",offered_qos_profiles TEXT NOT NULL";
  if (version >= 4) topics_table += ",type_description_hash TEXT NOT NULL";
  exec(db, topics_table + ")");
  exec(db,
       "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp "
       "INTEGER NOT NULL, data BLOB NOT NULL)");
  exec(db, "CREATE INDEX timestamp_idx ON messages (timestamp ASC)");
  if (version >= 3) {
    exec(db, "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL)");
    exec(db, "INSERT INTO schema VALUES(" + std::to_string(version) + ",'humble')");
    exec(db,
         "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,"
         "metadata TEXT NOT NULL)");
  }
  if (version >= 4) {
    exec(db,
         "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,"
         "encoding TEXT NOT NULL,encoded_message_definition TEXT NOT NULL,type_description_hash "
         "TEXT NOT NULL)");
  }
  for (const FixtureTopic& t : topics) {
    std::string sql = "INSERT INTO topics VALUES(" + std::to_string(t.id) + ",'" + t.name + "','" +
                      t.type + "','cdr'";
    if (version >= 2) sql += ",''";
    if (version >= 4) sql += ",''";
    exec(db, sql + ")");
  }
  exec(db, "BEGIN");
  sqlite3_stmt* insert = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(?,?,?)", -1,
                     &insert, nullptr);
  for (const FixtureMessage& m : messages) {
    const std::vector<std::byte> data = zstd_messages ? zstd(m.data) : m.data;
    sqlite3_bind_int(insert, 1, m.topic_id);
    sqlite3_bind_int64(insert, 2, m.timestamp_ns);
    sqlite3_bind_blob(insert, 3, data.data(), static_cast<int>(data.size()), SQLITE_TRANSIENT);
    if (sqlite3_step(insert) != SQLITE_DONE) throw std::runtime_error("insert");
    sqlite3_reset(insert);
  }
  sqlite3_finalize(insert);
  exec(db, "COMMIT");
  sqlite3_close(db);
}

void zstdFile(const std::string& in, const std::string& out) {
  std::ifstream f(in, std::ios::binary);
  std::vector<char> c((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(c.size());
  std::memcpy(bytes.data(), c.data(), c.size());
  const auto z = zstd(bytes);
  std::ofstream o(out, std::ios::binary);
  o.write(reinterpret_cast<const char*>(z.data()), static_cast<std::streamsize>(z.size()));
}

}  // namespace apfm::bag::test
