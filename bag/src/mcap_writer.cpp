#include "apfm/bag/mcap_writer.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "apfm/error.h"
#include "mcap_format.h"

namespace apfm::bag {
namespace {

// The opcodes and record helpers of mcap_format.h.
using namespace mcap;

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

}  // namespace

McapWriter::McapWriter(std::string path, Options options)
    : path_(std::move(path)),
      options_(std::move(options)),
      file_(path_),
      chunk_(options_.zstd_level),
      sealing_(options_.zstd_level) {
  write(std::string_view(reinterpret_cast<const char*>(mcap::kMagic), sizeof(mcap::kMagic)));
  std::string header;
  putString(header, options_.profile);
  putString(header, options_.library);
  writeRecord(static_cast<std::uint8_t>(Opcode::kHeader), header);
}

McapWriter::~McapWriter() = default;

void McapWriter::write(std::string_view bytes) {
  file_.append(bytes);
  data_crc_ = mcap::crc32(bytes, data_crc_);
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
  chunk_.addMessage(channel_id, sequences_[channel_id]++, log_time_ns, publish_time_ns, data);
  if (chunk_.size() >= options_.chunk_bytes) flushChunk();
}

void McapWriter::addChunk(const McapChunk::Sealed& chunk) {
  for (const auto& [channel, count] : chunk.counts) {
    if (channel >= channel_count_) throw Error(path_ + ": a chunk with an unknown channel");
  }
  flushChunk();
  writePendingChunk();
  writeChunk(chunk);
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  writePendingChunk();
  std::swap(chunk_, sealing_);
  pending_ = std::async(std::launch::async, [this] { sealing_.seal(sealed_); });
}

void McapWriter::writePendingChunk() {
  if (!pending_) return;
  std::future<void> pending = std::move(*pending_);
  pending_.reset();
  try {
    pending.get();
  } catch (const std::exception& e) {
    throw Error(path_ + ": " + e.what());
  }
  writeChunk(sealed_);
}

void McapWriter::writeChunk(const McapChunk::Sealed& chunk) {
  ChunkIndex index;
  index.start_time = chunk.start_time;
  index.end_time = chunk.end_time;
  index.offset = offset_;
  index.length = chunk.record_length;
  for (const auto& [channel, at] : chunk.index_offsets) {
    index.index_offsets.emplace_back(channel, offset_ + at);
  }
  index.index_length = chunk.bytes.size() - chunk.record_length;
  index.compressed_size = chunk.compressed_size;
  index.uncompressed_size = chunk.uncompressed_size;
  file_.append(chunk.bytes);
  data_crc_ = mcap::crc32Combine(data_crc_, chunk.crc, chunk.bytes.size());
  offset_ += chunk.bytes.size();
  chunks_.push_back(std::move(index));

  std::uint64_t messages = 0;
  for (const auto& [channel, count] : chunk.counts) {
    channel_counts_[channel] += count;
    messages += count;
  }
  if (messages == 0) return;
  start_time_ = message_count_ == 0 ? chunk.start_time : std::min(start_time_, chunk.start_time);
  end_time_ = message_count_ == 0 ? chunk.end_time : std::max(end_time_, chunk.end_time);
  message_count_ += messages;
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
  putU32(tail, mcap::crc32(tail));
  tail.append(reinterpret_cast<const char*>(mcap::kMagic), sizeof(mcap::kMagic));
  file_.append(tail);
  file_.commit();
  closed_ = true;
}

}  // namespace apfm::bag
