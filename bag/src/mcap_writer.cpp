#include "apfm/bag/mcap_writer.h"

#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "apfm/error.h"
#include "mcap_format.h"

namespace apfm::bag {
namespace {

using mcap::Opcode;

template <typename T>
void putLe(std::string& out, T value) {
  char bytes[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    bytes[i] = static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xFF);
  }
  out.append(bytes, sizeof(T));
}

void putU8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }
void putU16(std::string& out, std::uint16_t v) { putLe(out, v); }
void putU32(std::string& out, std::uint32_t v) { putLe(out, v); }
void putU64(std::string& out, std::uint64_t v) { putLe(out, v); }

std::uint32_t length32(std::size_t n, std::string_view what) {
  if (n > std::numeric_limits<std::uint32_t>::max()) {
    throw Error(std::string(what) + " is longer than MCAP allows");
  }
  return static_cast<std::uint32_t>(n);
}

void putString(std::string& out, std::string_view s) {
  putU32(out, length32(s.size(), "a string"));
  out.append(s);
}

// A Map<string, string>: its byte length, then the pairs (keys in order: std::map keeps them).
void putStringMap(std::string& out, const std::map<std::string, std::string>& entries) {
  std::string body;
  for (const auto& [key, value] : entries) {
    putString(body, key);
    putString(body, value);
  }
  putU32(out, length32(body.size(), "a map"));
  out += body;
}

void appendRecord(std::string& out, Opcode opcode, std::string_view content) {
  putU8(out, static_cast<std::uint8_t>(opcode));
  putU64(out, content.size());
  out.append(content);
}

std::uint32_t crcOf(std::string_view bytes, std::uint32_t crc = 0) {
  return mcap::crc32(std::as_bytes(std::span(bytes.data(), bytes.size())), crc);
}

}  // namespace

McapWriter::McapWriter(std::string path, Options options)
    : path_(std::move(path)), options_(std::move(options)), file_(path_) {
  write(std::string_view(reinterpret_cast<const char*>(mcap::kMagic), sizeof(mcap::kMagic)));
  std::string header;
  putString(header, options_.profile);
  putString(header, options_.library);
  writeRecord(static_cast<std::uint8_t>(Opcode::kHeader), header);
}

McapWriter::~McapWriter() = default;

void McapWriter::write(std::string_view bytes) {
  file_.append(bytes);
  data_crc_ = crcOf(bytes, data_crc_);
  offset_ += bytes.size();
}

void McapWriter::writeRecord(std::uint8_t opcode, std::string_view content) {
  record_.clear();
  appendRecord(record_, static_cast<Opcode>(opcode), content);
  write(record_);
}

std::uint16_t McapWriter::addSchema(std::string_view name, std::string_view encoding,
                                    std::string_view data) {
  if (schema_count_ == std::numeric_limits<std::uint16_t>::max()) {
    throw Error(path_ + ": too many schemas");
  }
  const std::uint16_t id = ++schema_count_;
  std::string content;
  putU16(content, id);
  putString(content, name);
  putString(content, encoding);
  putString(content, data);
  // After the chunk before it, as if chunks were written when full.
  writePendingChunk();
  writeRecord(static_cast<std::uint8_t>(Opcode::kSchema), content);
  appendRecord(schemas_, Opcode::kSchema, content);
  return id;
}

std::uint16_t McapWriter::addChannel(std::string_view topic, std::string_view message_encoding,
                                     std::uint16_t schema_id,
                                     const std::map<std::string, std::string>& metadata) {
  if (channel_count_ == std::numeric_limits<std::uint16_t>::max()) {
    throw Error(path_ + ": too many channels");
  }
  const std::uint16_t id = channel_count_++;
  std::string content;
  putU16(content, id);
  putU16(content, schema_id);
  putString(content, topic);
  putString(content, message_encoding);
  putStringMap(content, metadata);
  // After the chunk before it, as if chunks were written when full.
  writePendingChunk();
  writeRecord(static_cast<std::uint8_t>(Opcode::kChannel), content);
  appendRecord(channels_, Opcode::kChannel, content);
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::addMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                            std::uint64_t publish_time_ns, std::string_view data) {
  if (channel_id >= channel_count_) throw Error(path_ + ": a message on an unknown channel");
  if (chunk_.empty()) {
    chunk_start_time_ = log_time_ns;
    chunk_end_time_ = log_time_ns;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time_ns);
  chunk_end_time_ = std::max(chunk_end_time_, log_time_ns);
  if (message_count_ == 0) start_time_ = end_time_ = log_time_ns;
  start_time_ = std::min(start_time_, log_time_ns);
  end_time_ = std::max(end_time_, log_time_ns);
  ++message_count_;
  ++channel_counts_[channel_id];

  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_.size());
  putU8(chunk_, static_cast<std::uint8_t>(Opcode::kMessage));
  putU64(chunk_, 2 + 4 + 8 + 8 + data.size());
  putU16(chunk_, channel_id);
  putU32(chunk_, sequences_[channel_id]++);
  putU64(chunk_, log_time_ns);
  putU64(chunk_, publish_time_ns);
  chunk_.append(data);
  if (chunk_.size() >= options_.chunk_bytes) flushChunk();
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  writePendingChunk();
  PendingChunk pending;
  pending.start_time = chunk_start_time_;
  pending.end_time = chunk_end_time_;
  pending.uncompressed_size = chunk_.size();
  pending.index = std::move(chunk_index_);
  pending.compressed =
      std::async(std::launch::async, [records = std::move(chunk_), level = options_.zstd_level] {
        Compressed out;
        out.crc = crcOf(records);
        out.bytes.resize(ZSTD_compressBound(records.size()));
        const std::size_t n = ZSTD_compress(out.bytes.data(), out.bytes.size(), records.data(),
                                            records.size(), level);
        if (ZSTD_isError(n)) throw std::runtime_error(ZSTD_getErrorName(n));
        out.bytes.resize(n);
        return out;
      });
  pending_ = std::move(pending);
  chunk_ = std::string();
  chunk_.reserve(options_.chunk_bytes + options_.chunk_bytes / 8);
  chunk_index_.clear();
}

void McapWriter::writePendingChunk() {
  if (!pending_) return;
  PendingChunk pending = std::move(*pending_);
  pending_.reset();
  Compressed compressed;
  try {
    compressed = pending.compressed.get();
  } catch (const std::exception& e) {
    throw Error(path_ + ": zstd compression failed: " + e.what());
  }
  const std::uint64_t n = compressed.bytes.size();
  ChunkIndex index;
  index.start_time = pending.start_time;
  index.end_time = pending.end_time;
  index.offset = offset_;
  index.compressed_size = n;
  index.uncompressed_size = pending.uncompressed_size;

  std::string content;
  content.reserve(n + 64);
  putU64(content, pending.start_time);
  putU64(content, pending.end_time);
  putU64(content, pending.uncompressed_size);
  putU32(content, compressed.crc);
  putString(content, "zstd");
  putU64(content, n);
  content += compressed.bytes;
  writeRecord(static_cast<std::uint8_t>(Opcode::kChunk), content);
  index.length = offset_ - index.offset;

  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : pending.index) {
    index.index_offsets[channel] = offset_;
    std::string body;
    putU16(body, channel);
    putU32(body, length32(entries.size() * 16, "a message index"));
    for (const auto& [time, at] : entries) {
      putU64(body, time);
      putU64(body, at);
    }
    writeRecord(static_cast<std::uint8_t>(Opcode::kMessageIndex), body);
  }
  index.index_length = offset_ - indexes_start;
  chunks_.push_back(std::move(index));
}

void McapWriter::addMetadata(std::string_view name,
                             const std::map<std::string, std::string>& entries) {
  // A metadata record is a record of the data section, not of a chunk: the open chunk goes
  // first so that the file's records stay in time order.
  flushChunk();
  writePendingChunk();
  std::string content;
  putString(content, name);
  putStringMap(content, entries);
  const std::uint64_t at = offset_;
  writeRecord(static_cast<std::uint8_t>(Opcode::kMetadata), content);
  std::string index;
  putU64(index, at);
  putU64(index, offset_ - at);
  putString(index, name);
  appendRecord(metadata_index_, Opcode::kMetadataIndex, index);
  ++metadata_count_;
}

std::string McapWriter::summary(std::vector<std::pair<std::uint8_t, std::string>>& groups) const {
  groups.emplace_back(static_cast<std::uint8_t>(Opcode::kSchema), schemas_);
  groups.emplace_back(static_cast<std::uint8_t>(Opcode::kChannel), channels_);

  std::string stats;
  putU64(stats, message_count_);
  putU16(stats, schema_count_);
  putU32(stats, channel_count_);
  putU32(stats, 0);  // attachments
  putU32(stats, metadata_count_);
  putU32(stats, length32(chunks_.size(), "the chunk count"));
  putU64(stats, start_time_);
  putU64(stats, end_time_);
  std::string counts;
  for (const auto& [channel, count] : channel_counts_) {
    putU16(counts, channel);
    putU64(counts, count);
  }
  putU32(stats, length32(counts.size(), "the channel counts"));
  stats += counts;
  std::string stats_record;
  appendRecord(stats_record, Opcode::kStatistics, stats);
  groups.emplace_back(static_cast<std::uint8_t>(Opcode::kStatistics), stats_record);

  groups.emplace_back(static_cast<std::uint8_t>(Opcode::kMetadataIndex), metadata_index_);

  std::string chunk_indexes;
  for (const ChunkIndex& c : chunks_) {
    std::string body;
    putU64(body, c.start_time);
    putU64(body, c.end_time);
    putU64(body, c.offset);
    putU64(body, c.length);
    std::string offsets;
    for (const auto& [channel, at] : c.index_offsets) {
      putU16(offsets, channel);
      putU64(offsets, at);
    }
    putU32(body, length32(offsets.size(), "the message index offsets"));
    body += offsets;
    putU64(body, c.index_length);
    putString(body, "zstd");
    putU64(body, c.compressed_size);
    putU64(body, c.uncompressed_size);
    appendRecord(chunk_indexes, Opcode::kChunkIndex, body);
  }
  groups.emplace_back(static_cast<std::uint8_t>(Opcode::kChunkIndex), chunk_indexes);

  std::string out;
  for (const auto& [opcode, records] : groups) out += records;
  return out;
}

void McapWriter::close() {
  if (closed_) throw Error(path_ + ": the MCAP file is already closed");
  flushChunk();
  writePendingChunk();
  std::string data_end;
  putU32(data_end, data_crc_);
  writeRecord(static_cast<std::uint8_t>(Opcode::kDataEnd), data_end);

  // From here on the CRC that counts is the summary's, which starts at the summary.
  const std::uint64_t summary_start = offset_;
  std::vector<std::pair<std::uint8_t, std::string>> groups;
  std::string tail = summary(groups);
  const std::uint64_t summary_offset_start = summary_start + tail.size();
  std::uint64_t group_start = summary_start;
  for (const auto& [opcode, records] : groups) {
    if (records.empty()) continue;
    std::string offset;
    putU8(offset, opcode);
    putU64(offset, group_start);
    putU64(offset, records.size());
    appendRecord(tail, Opcode::kSummaryOffset, offset);
    group_start += records.size();
  }
  // The footer: its opcode, length and the two offsets are under the CRC, the CRC itself not.
  putU8(tail, static_cast<std::uint8_t>(Opcode::kFooter));
  putU64(tail, 8 + 8 + 4);
  putU64(tail, summary_start);
  putU64(tail, summary_offset_start);
  putU32(tail, crcOf(tail));
  tail.append(reinterpret_cast<const char*>(mcap::kMagic), sizeof(mcap::kMagic));
  file_.append(tail);
  file_.commit();
  closed_ = true;
}

}  // namespace apfm::bag
