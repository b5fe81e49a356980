#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace apfm::bag::test {

/// A hostile MCAP file made record by record from the specification (https://mcap.dev/spec),
/// not by the library's writer: chunks may claim any size, indexes point anywhere, any number of
/// times. Summary CRCs are 0 (not checked).
class McapBuilder {
 public:
  McapBuilder() {
    bytes_.assign("\x89MCAP0\r\n", 8);
    record(0x01, str("ros2") + str("hostile"));
  }

  static std::string u16(std::uint16_t v) { return le(v, 2); }
  static std::string u32(std::uint32_t v) { return le(v, 4); }
  static std::string u64(std::uint64_t v) { return le(v, 8); }
  static std::string str(const std::string& s) {
    return u32(static_cast<std::uint32_t>(s.size())) + s;
  }
  static std::string bytes(const std::vector<std::byte>& b) {
    return std::string(reinterpret_cast<const char*>(b.data()), b.size());
  }

  /// A record's bytes: opcode, length, content.
  static std::string recordBytes(std::uint8_t op, const std::string& content) {
    return std::string(1, static_cast<char>(op)) + u64(content.size()) + content;
  }
  /// Appends a record; returns its offset.
  std::uint64_t record(std::uint8_t op, const std::string& content) {
    const std::uint64_t at = bytes_.size();
    bytes_ += recordBytes(op, content);
    return at;
  }

  static std::string schema(std::uint16_t id, const std::string& name) {
    return recordBytes(0x03, u16(id) + str(name) + str("ros2msg") + str(""));
  }
  static std::string channel(std::uint16_t id, std::uint16_t schema_id, const std::string& topic) {
    return recordBytes(0x04, u16(id) + u16(schema_id) + str(topic) + str("cdr") + u32(0));
  }
  static std::string message(std::uint16_t channel_id, std::uint64_t log_time,
                             const std::string& data) {
    return recordBytes(0x05, u16(channel_id) + u32(0) + u64(log_time) + u64(log_time) + data);
  }
  /// A chunk record's content: `records` as given, claimed `uncompressed_size`, `compression`.
  std::uint64_t chunk(const std::string& records, std::uint64_t uncompressed_size,
                      const std::string& compression) {
    const std::uint64_t at = record(0x06, u64(0) + u64(0) + u64(uncompressed_size) + u32(0) +
                                              str(compression) + u64(records.size()) + records);
    chunks_.push_back({at, bytes_.size() - at});
    return at;
  }
  std::uint64_t size() const { return bytes_.size(); }

  /// Data end, then a summary of `summary` records (schema, channel, statistics, chunk indexes
  /// of `index` as {offset, length}) and the footer.
  struct Span {
    std::uint64_t offset, length;
  };
  const std::vector<Span>& chunks() const { return chunks_; }
  static std::string statistics(std::uint64_t messages, std::uint16_t channel,
                                std::uint64_t count) {
    return recordBytes(0x0B, u64(messages) + u16(1) + u32(1) + u32(0) + u32(0) + u32(1) + u64(0) +
                                 u64(0) + u32(10) + u16(channel) + u64(count));
  }
  static std::string chunkIndex(const Span& chunk, std::uint16_t channel) {
    return recordBytes(0x08, u64(0) + u64(0) + u64(chunk.offset) + u64(chunk.length) + u32(10) +
                                 u16(channel) + u64(0) + u64(0) + str("") + u64(0) + u64(0));
  }
  std::string finish(const std::string& summary) {
    record(0x0F, u32(0));
    const std::uint64_t summary_start = summary.empty() ? 0 : bytes_.size();
    bytes_ += summary;
    record(0x02, u64(summary_start) + u64(0) + u32(0));
    bytes_.append("\x89MCAP0\r\n", 8);
    return bytes_;
  }
  /// The file without summary nor footer (read by a linear scan).
  std::string unfinished() const { return bytes_; }

  static void write(const std::string& path, const std::string& content) {
    std::ofstream(path, std::ios::binary) << content;
  }

 private:
  static std::string le(std::uint64_t v, int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
    return out;
  }
  std::string bytes_;
  std::vector<Span> chunks_;
};

}  // namespace apfm::bag::test
