#include "apfm/bag/mcap_reader.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cstring>
#include <future>
#include <limits>
#include <thread>

#include "apfm/error.h"
#include "byte_cursor.h"
#include "file_bytes.h"
#include "mcap_format.h"

namespace apfm::bag {
namespace {

using mcap::Opcode;

constexpr std::uint64_t kRecordHead = 9;     // opcode + uint64 length
constexpr std::uint64_t kFooterRecord = 29;  // head + summary_start, summary_offset_start, crc

std::string offsetText(std::uint64_t offset) { return "byte " + std::to_string(offset); }

}  // namespace

// What a pass over records does with the messages it meets: count them (info) or hand the
// wanted ones to the caller.
struct McapReader::Walk {
  const std::vector<bool>* wanted = nullptr;
  const MessageFn* fn = nullptr;
  bool count = false;
  bool check_data_crc = false;
  std::uint64_t number = 0;
  const std::atomic<bool>* cancel = nullptr;
  const ProgressFn* progress = nullptr;
  std::uint64_t total_bytes = 1;
  /// A part read beside others: its damage goes here (merged in order after), and schema and
  /// channel records are taken under records_mutex_.
  std::vector<std::string>* damage = nullptr;
};

McapReader::McapReader(const std::string& path)
    : name_(path), file_(std::make_unique<FileBytes>(FileBytes::map(path))) {
  open();
}

McapReader::McapReader(const std::string& name, FileBytes bytes)
    : name_(name), file_(std::make_unique<FileBytes>(std::move(bytes))) {
  open();
}

McapReader::~McapReader() = default;

void McapReader::addDamage(std::uint64_t offset, const std::string& what) {
  damage_.push_back(name_ + ": " + offsetText(offset) + ": " + what);
}

void McapReader::addDamage(Walk& walk, std::uint64_t offset, const std::string& what) {
  if (!walk.damage) return addDamage(offset, what);
  walk.damage->push_back(name_ + ": " + offsetText(offset) + ": " + what);
}

void McapReader::addChannel(std::uint16_t id, std::uint16_t schema_id, const std::string& topic) {
  if (channel_topic_.count(id)) return;
  const auto schema = schemas_.find(schema_id);
  const std::string type = schema == schemas_.end() ? std::string() : schema->second.name;
  // Channels of one topic (several publishers) share its TopicInfo; found by hash, as a file
  // may define tens of thousands of channels.
  const auto [known, added] = topic_by_name_.try_emplace(topic, info_.topics.size());
  channel_topic_[id] = known->second;
  if (!added) return;
  info_.topics.push_back(TopicInfo{topic, type, 0});
  topic_schema_data_.push_back(schema == schemas_.end() ? std::string() : schema->second.data);
}

void McapReader::readSchema(ByteCursor& r) {
  const std::uint16_t id = r.u16();
  Schema schema;
  schema.name = r.string();
  (void)r.string();  // encoding
  const auto data = r.bytes32();
  schema.data.assign(reinterpret_cast<const char*>(data.data()), data.size());
  schemas_[id] = std::move(schema);
}

const std::string& McapReader::schemaData(std::size_t topic) const {
  (void)info();  // a file without a summary knows its channels after the scan
  static const std::string kNone;
  return topic < topic_schema_data_.size() ? topic_schema_data_[topic] : kNone;
}

void McapReader::open() {
  info_.storage = "mcap";
  info_.files = {name_};
  const auto bytes = file_->bytes();
  if (bytes.empty()) throw Error(name_ + ": the file is empty");
  if (bytes.size() < 8 || std::memcmp(bytes.data(), mcap::kMagic, 8) != 0) {
    throw Error(name_ + ": not an MCAP file (no MCAP magic at byte 0)");
  }
  // The header record must follow the magic.
  try {
    ByteCursor c(bytes.subspan(8));
    if (c.u8() != static_cast<std::uint8_t>(Opcode::kHeader)) throw ByteCursor::End{};
    ByteCursor h(c.bytes64());
    profile_ = h.string();
    library_ = h.string();
  } catch (const ByteCursor::End&) {
    throw Error(name_ + ": byte 8: no MCAP header record (truncated or not an MCAP file)");
  }

  const std::uint64_t size = bytes.size();
  if (size >= 8 + kFooterRecord + 8 && std::memcmp(bytes.data() + size - 8, mcap::kMagic, 8) == 0) {
    const std::uint64_t footer_pos = size - 8 - kFooterRecord;
    ByteCursor f(bytes.subspan(footer_pos));
    const std::uint8_t op = f.u8();
    const std::uint64_t len = f.u64();
    const std::uint64_t summary_start = f.u64();
    (void)f.u64();  // summary_offset_start: the summary is read whole, the groups not needed
    if (op == static_cast<std::uint8_t>(Opcode::kFooter) && len == 20) {
      if (summary_start != 0) {
        indexed_ = readSummary(summary_start, footer_pos);
        if (!indexed_) {
          // What readSummary filled may be partial: start again from the data section.
          info_ = BagInfo{"mcap", {name_}, 0, 0, 0, {}};
          schemas_.clear();
          channel_topic_.clear();
          topic_by_name_.clear();
          topic_schema_data_.clear();
          chunks_.clear();
          metadata_records_.clear();
        }
      }
    } else {
      addDamage(footer_pos, "no valid footer; read by a linear scan");
    }
  } else {
    addDamage(size, "the file ends without a footer (truncated?); read by a linear scan");
  }
}

bool McapReader::readSummary(std::uint64_t summary_start, std::uint64_t footer_pos) {
  const auto bytes = file_->bytes();
  if (summary_start < 8 || summary_start > footer_pos) {
    addDamage(footer_pos,
              "the footer's summary offset lies outside the file; read by a linear scan");
    return false;
  }
  ByteCursor f(bytes.subspan(footer_pos + 25));
  const std::uint32_t crc = f.u32();
  if (crc != 0) {
    // The summary CRC covers the summary and the footer up to its own field.
    const auto covered = bytes.subspan(summary_start, footer_pos + 25 - summary_start);
    if (mcap::crc32(covered) != crc) {
      addDamage(summary_start, "the summary's CRC does not match; read by a linear scan");
      return false;
    }
  }
  bool have_statistics = false;
  std::uint64_t pos = summary_start;
  try {
    ByteCursor c(bytes.subspan(summary_start, footer_pos - summary_start));
    while (!c.atEnd()) {
      pos = summary_start + c.offset();
      const auto op = static_cast<Opcode>(c.u8());
      ByteCursor r(c.bytes64());
      switch (op) {
        case Opcode::kSchema:
          readSchema(r);
          break;
        case Opcode::kChannel: {
          const std::uint16_t id = r.u16();
          const std::uint16_t schema = r.u16();
          addChannel(id, schema, r.string());
          break;
        }
        case Opcode::kStatistics: {
          have_statistics = true;
          info_.messages = r.u64();
          (void)r.u16();  // schema count
          (void)r.u32();  // channel count
          (void)r.u32();  // attachment count
          (void)r.u32();  // metadata count
          (void)r.u32();  // chunk count
          info_.start_time_ns = static_cast<std::int64_t>(r.u64());
          info_.end_time_ns = static_cast<std::int64_t>(r.u64());
          ByteCursor counts(r.bytes32());
          while (!counts.atEnd()) {
            const std::uint16_t channel = counts.u16();
            const std::uint64_t n = counts.u64();
            if (auto it = channel_topic_.find(channel); it != channel_topic_.end()) {
              info_.topics[it->second].count += n;
            }
          }
          break;
        }
        case Opcode::kChunkIndex: {
          ChunkIndex ci;
          ci.start_time = r.u64();
          (void)r.u64();  // end time
          ci.offset = r.u64();
          ci.length = r.u64();
          ByteCursor offsets(r.bytes32());
          while (!offsets.atEnd()) {
            ci.channels.push_back(offsets.u16());
            (void)offsets.u64();
          }
          if (ci.offset < 8 || ci.offset > bytes.size() || ci.length > bytes.size() - ci.offset) {
            throw ByteCursor::End{};
          }
          chunks_.push_back(std::move(ci));
          break;
        }
        case Opcode::kMetadataIndex: {
          const std::uint64_t offset = r.u64();
          const std::uint64_t length = r.u64();
          if (offset < 8 || offset > bytes.size() || length > bytes.size() - offset) {
            throw ByteCursor::End{};
          }
          metadata_records_.emplace_back(offset, length);
          break;
        }
        default:
          break;  // attachment indexes, summary offsets, unknown records: nothing needed
      }
    }
  } catch (const ByteCursor::End&) {
    addDamage(pos, "a summary record is cut short; read by a linear scan");
    return false;
  }
  // Statistics give the counts; without them the counts need the messages (a linear scan).
  if (!have_statistics) return false;
  // Channels of the summary that the statistics name with no messages still count as topics;
  // a summary without chunk indexes but with messages holds them outside chunks: scan.
  if (chunks_.empty() && info_.messages > 0) return false;
  dropRepeatedChunks();
  std::stable_sort(chunks_.begin(), chunks_.end(), [](const ChunkIndex& a, const ChunkIndex& b) {
    return a.start_time != b.start_time ? a.start_time < b.start_time : a.offset < b.offset;
  });
  return true;
}

void McapReader::dropRepeatedChunks() {
  // Each chunk is read once: an index repeated (the same chunk indexed many times) is merged,
  // one that overlaps a chunk already indexed is refused; the count of each is one line.
  std::stable_sort(chunks_.begin(), chunks_.end(),
                   [](const ChunkIndex& a, const ChunkIndex& b) { return a.offset < b.offset; });
  std::vector<ChunkIndex> kept;
  kept.reserve(chunks_.size());
  std::uint64_t repeated = 0, overlapping = 0, first_overlap = 0;
  for (ChunkIndex& ci : chunks_) {
    if (!kept.empty()) {
      const ChunkIndex& last = kept.back();
      if (ci.offset == last.offset && ci.length == last.length) {
        ++repeated;
        continue;
      }
      if (ci.offset < last.offset + last.length) {
        if (overlapping++ == 0) first_overlap = ci.offset;
        continue;
      }
    }
    kept.push_back(std::move(ci));
  }
  chunks_ = std::move(kept);
  if (repeated > 0) {
    addDamage(chunks_.front().offset,
              std::to_string(repeated) + " chunk indexes repeat another; each chunk read once");
  }
  if (overlapping > 0) {
    addDamage(first_overlap,
              std::to_string(overlapping) + " chunk indexes overlap another chunk; skipped");
  }
}

const BagInfo& McapReader::info() const {
  if (!indexed_ && !scanned_) {
    // A file without a usable summary is counted by reading it once.
    auto* self = const_cast<McapReader*>(this);
    Walk walk;
    walk.count = true;
    walk.check_data_crc = true;
    self->linearScan(walk);
    self->scanned_ = true;
  }
  return info_;
}

const std::map<std::string, std::map<std::string, std::string>>& McapReader::metadata() const {
  if (!indexed_) {
    (void)info();
    return metadata_;
  }
  if (metadata_.empty() && !metadata_records_.empty()) {
    auto* self = const_cast<McapReader*>(this);
    for (const auto& [offset, length] : metadata_records_) {
      try {
        ByteCursor c(file_->bytes().subspan(offset, length));
        if (c.u8() != static_cast<std::uint8_t>(Opcode::kMetadata)) throw ByteCursor::End{};
        ByteCursor r(c.bytes64());
        std::string name = r.string();
        self->metadata_[std::move(name)] = r.stringMap();
      } catch (const ByteCursor::End&) {
        self->addDamage(offset, "a metadata record is cut short; skipped");
      }
    }
  }
  return metadata_;
}

void McapReader::linearScan(Walk& walk) {
  const auto bytes = file_->bytes();
  walk.total_bytes = bytes.size();
  // The header was checked in open(); records follow it.
  walkRecords(bytes.subspan(8), 8, false, walk);
}

void McapReader::walkRecords(std::span<const std::byte> bytes, std::uint64_t base, bool in_chunk,
                             Walk& walk) {
  std::uint64_t pos = 0;
  const std::uint64_t n = bytes.size();
  while (pos < n) {
    const std::uint64_t at = base + pos;
    if (n - pos < kRecordHead) {
      addDamage(walk, at,
                in_chunk ? "a record in the chunk is cut short; the rest skipped"
                         : "the file is truncated inside a record; the rest skipped");
      return;
    }
    const auto op = static_cast<Opcode>(std::to_integer<std::uint8_t>(bytes[pos]));
    std::uint64_t len = 0;
    for (int i = 7; i >= 0; --i) {
      len = (len << 8) |
            std::to_integer<std::uint64_t>(bytes[pos + 1 + static_cast<std::uint64_t>(i)]);
    }
    if (len > n - pos - kRecordHead) {
      addDamage(walk, at,
                in_chunk ? "a record runs past the end of its chunk; the rest skipped"
                         : "a record runs past the end of the file (truncated); the rest "
                           "skipped");
      return;
    }
    const auto content = bytes.subspan(pos + kRecordHead, len);
    if (walk.cancel && walk.cancel->load()) throw Error(name_ + ": cancelled");
    try {
      ByteCursor r(content);
      switch (op) {
        case Opcode::kSchema: {
          std::unique_lock lock(records_mutex_, std::defer_lock);
          if (walk.damage) lock.lock();
          readSchema(r);
          break;
        }
        case Opcode::kChannel: {
          const std::uint16_t id = r.u16();
          const std::uint16_t schema = r.u16();
          std::unique_lock lock(records_mutex_, std::defer_lock);
          if (walk.damage) lock.lock();
          addChannel(id, schema, r.string());
          break;
        }
        case Opcode::kMessage: {
          const std::uint16_t channel = r.u16();
          (void)r.u32();  // sequence
          const auto log_time = static_cast<std::int64_t>(r.u64());
          (void)r.u64();  // publish time
          ++walk.number;
          const auto topic = channel_topic_.find(channel);
          if (topic == channel_topic_.end()) {
            addDamage(walk, at,
                      "a message on channel " + std::to_string(channel) +
                          ", which no channel record defines; skipped");
            break;
          }
          if (walk.count) {
            TopicInfo& t = info_.topics[topic->second];
            if (info_.messages == 0 || log_time < info_.start_time_ns)
              info_.start_time_ns = log_time;
            if (info_.messages == 0 || log_time > info_.end_time_ns) info_.end_time_ns = log_time;
            ++t.count;
            ++info_.messages;
          }
          if (walk.fn && (*walk.wanted)[topic->second]) {
            (*walk.fn)(BagMessage{topic->second, log_time, walk.number, r.take(r.left())});
          }
          break;
        }
        case Opcode::kChunk:
          if (!in_chunk) {
            readChunk(content, at, walk);
            file_->release(content);
          }
          break;
        case Opcode::kMetadata:
          if (walk.count) {
            std::string name = r.string();
            metadata_[std::move(name)] = r.stringMap();
          }
          break;
        case Opcode::kDataEnd:
          if (!in_chunk) {
            const std::uint32_t crc = r.u32();
            if (walk.check_data_crc && crc != 0 &&
                mcap::crc32(file_->bytes().subspan(0, static_cast<std::size_t>(at))) != crc) {
              addDamage(walk, at, "the data section's CRC does not match");
            }
            file_->release(file_->bytes().subspan(0, static_cast<std::size_t>(at)));
            return;  // the summary follows: nothing more of the data section
          }
          break;
        case Opcode::kFooter:
          return;
        default:
          break;  // attachments, indexes, private and unknown opcodes: skipped
      }
    } catch (const ByteCursor::End&) {
      addDamage(walk, at, "a record is shorter than its fields; skipped");
    }
    pos += kRecordHead + len;
    if (!in_chunk && walk.progress && *walk.progress) {
      (*walk.progress)(static_cast<double>(base + pos) / static_cast<double>(walk.total_bytes));
    }
  }
}

std::string McapReader::unpackChunk(std::span<const std::byte> content,
                                    std::vector<std::byte>& buffer,
                                    std::span<const std::byte>& plain) {
  std::uint64_t uncompressed_size = 0;
  std::uint32_t crc = 0;
  std::string compression;
  std::span<const std::byte> records;
  try {
    ByteCursor r(content);
    (void)r.u64();  // message start time
    (void)r.u64();  // message end time
    uncompressed_size = r.u64();
    crc = r.u32();
    compression = r.string();
    records = r.bytes64();
  } catch (const ByteCursor::End&) {
    return "a chunk is shorter than its fields; skipped";
  }
  plain = records;
  if (!compression.empty()) {
    // The size comes from the file: believed only within the bounds before anything is
    // allocated for it (real chunks are a few MB and compress far less than 4096:1).
    if (!believableSize(uncompressed_size, records.size())) {
      return "a chunk claims " + std::to_string(uncompressed_size) +
             " bytes uncompressed, more than is believable (at most " +
             std::to_string(kMaxDecompressedBytes >> 20) + " MiB, and " +
             std::to_string(kMaxCompressionRatio) + " times its compressed size); skipped";
    }
    // The buffer grows with what decompresses, never past the claimed size: bytes that only
    // claim a large size cost no more than they give.
    const auto claimed = static_cast<std::size_t>(uncompressed_size);
    const auto grow = [&](std::size_t done) {
      if (done < buffer.size() || buffer.size() >= claimed) return;
      buffer.resize(std::min(claimed, std::max<std::size_t>(buffer.size() * 2, 1u << 20)));
    };
    buffer.resize(std::min<std::size_t>(claimed, 1u << 20));
    std::size_t out_done = 0;
    if (compression == "zstd") {
      ZSTD_DCtx* ctx = ZSTD_createDCtx();
      if (!ctx) return "no zstd decompression context; chunk skipped";
      ZSTD_inBuffer input{records.data(), records.size(), 0};
      std::size_t status = 1;
      for (;;) {
        grow(out_done);
        const std::size_t in_before = input.pos;
        ZSTD_outBuffer output{buffer.data(), buffer.size(), out_done};
        status = ZSTD_decompressStream(ctx, &output, &input);
        const bool progressed = output.pos != out_done || input.pos != in_before;
        out_done = output.pos;
        // A frame that ends with input left is followed by another (concatenated frames).
        if (ZSTD_isError(status) || !progressed || (status == 0 && input.pos == input.size)) {
          break;
        }
      }
      ZSTD_freeDCtx(ctx);
      if (ZSTD_isError(status) || status != 0 || out_done != claimed || input.pos != input.size) {
        return "a zstd chunk does not decompress (" +
               std::string(ZSTD_isError(status) ? ZSTD_getErrorName(status) : "wrong size") +
               "); skipped";
      }
    } else if (compression == "lz4") {
      LZ4F_dctx* ctx = nullptr;
      if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
        return "no lz4 decompression context; chunk skipped";
      }
      std::size_t in_done = 0;
      std::size_t status = 1;
      while (status != 0 && in_done < records.size()) {
        grow(out_done);
        if (out_done >= buffer.size()) break;
        std::size_t out_n = buffer.size() - out_done;
        std::size_t in_n = records.size() - in_done;
        status = LZ4F_decompress(ctx, buffer.data() + out_done, &out_n, records.data() + in_done,
                                 &in_n, nullptr);
        if (LZ4F_isError(status)) break;
        out_done += out_n;
        in_done += in_n;
        if (out_n == 0 && in_n == 0) break;
      }
      LZ4F_freeDecompressionContext(ctx);
      if (LZ4F_isError(status) || out_done != claimed) {
        return "an lz4 chunk does not decompress; skipped";
      }
    } else {
      return "a chunk compressed with \"" + compression + "\", unknown; skipped";
    }
    plain = std::span<const std::byte>(buffer.data(), claimed);
  } else if (uncompressed_size != records.size()) {
    return "an uncompressed chunk's size does not match its records; skipped";
  }
  if (crc != 0 && mcap::crc32(plain) != crc) return "a chunk's CRC does not match; skipped";
  return {};
}

void McapReader::readChunk(std::span<const std::byte> content, std::uint64_t offset, Walk& walk) {
  std::span<const std::byte> plain;
  if (std::string damage = unpackChunk(content, chunk_buffer_, plain); !damage.empty()) {
    addDamage(walk, offset, damage);
    return;
  }
  walkRecords(plain, offset, true, walk);
}

std::vector<McapReader::WantedChunk> McapReader::wantedChunks(
    const std::vector<bool>& wanted) const {
  const auto bytes = file_->bytes();
  std::vector<WantedChunk> todo;
  for (std::size_t i = 0; i < chunks_.size(); ++i) {
    const ChunkIndex& ci = chunks_[i];
    const bool any = ci.channels.empty() ||
                     std::any_of(ci.channels.begin(), ci.channels.end(), [&](std::uint16_t ch) {
                       auto it = channel_topic_.find(ch);
                       return it != channel_topic_.end() && wanted[it->second];
                     });
    if (!any) continue;
    WantedChunk w;
    w.index = i;
    try {
      ByteCursor c(bytes.subspan(ci.offset, ci.length));
      if (c.u8() != static_cast<std::uint8_t>(Opcode::kChunk)) throw ByteCursor::End{};
      w.content = c.bytes64();
      w.found = true;
    } catch (const ByteCursor::End&) {
    }
    todo.push_back(w);
  }
  return todo;
}

std::string McapReader::unpackWanted(const WantedChunk& chunk, std::vector<std::byte>& buffer,
                                     std::span<const std::byte>& plain) {
  if (!chunk.found) return "the chunk index points at no chunk; skipped";
  return unpackChunk(chunk.content, buffer, plain);
}

namespace {

// A wanted chunk made its records (or the damage that stops it), on any thread.
struct Unpacked {
  std::string damage;
  std::span<const std::byte> plain;
};

}  // namespace

void McapReader::readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                              const ProgressFn& progress, const std::atomic<bool>* cancel) {
  (void)info();
  Walk walk;
  walk.wanted = &wanted;
  walk.fn = &fn;
  walk.cancel = cancel;
  walk.progress = &progress;
  if (!indexed_) {
    linearScan(walk);
    return;
  }
  const auto bytes = file_->bytes();
  const std::vector<WantedChunk> todo = wantedChunks(wanted);
  const auto unpack = [](const WantedChunk& w, std::vector<std::byte>& buffer) {
    Unpacked u;
    u.damage = unpackWanted(w, buffer, u.plain);
    return u;
  };
  // Chunk k + 1 is decompressed (and its CRC checked) on a thread of its own while chunk k's
  // messages are handed out: the two take about as long.
  std::future<Unpacked> next;
  for (std::size_t k = 0; k < todo.size(); ++k) {
    if (cancel && cancel->load()) throw Error(name_ + ": cancelled");
    Unpacked u = k == 0 ? unpack(todo[k], chunk_buffer_) : next.get();
    if (k > 0) std::swap(chunk_buffer_, next_chunk_buffer_);
    if (k + 1 < todo.size()) {
      next = std::async(std::launch::async, unpack, std::cref(todo[k + 1]),
                        std::ref(next_chunk_buffer_));
    }
    const ChunkIndex& ci = chunks_[todo[k].index];
    if (!u.damage.empty()) {
      addDamage(ci.offset, u.damage);
    } else {
      walkRecords(u.plain, ci.offset, true, walk);
    }
    file_->release(bytes.subspan(ci.offset, ci.length));
    if (progress) {
      progress(static_cast<double>(todo[k].index + 1) / static_cast<double>(chunks_.size()));
    }
  }
  if (progress && !chunks_.empty()) progress(1.0);
}

std::vector<std::uint64_t> McapReader::readMessagesInParts(const std::vector<bool>& wanted,
                                                           const PartMessageFn& fn,
                                                           std::size_t parts,
                                                           const ProgressFn& progress,
                                                           const std::atomic<bool>* cancel) {
  (void)info();
  // Fewer than two chunks a part are not worth a thread.
  const std::vector<WantedChunk> todo =
      indexed_ ? wantedChunks(wanted) : std::vector<WantedChunk>{};
  parts = std::min(parts, todo.size() / 2);
  // Parts read at once share the channel table: only when the summary defined every channel a
  // chunk holds does no record inside a chunk add to it.
  const bool all_known = std::all_of(todo.begin(), todo.end(), [&](const WantedChunk& w) {
    const auto& channels = chunks_[w.index].channels;
    return !channels.empty() &&
           std::all_of(channels.begin(), channels.end(),
                       [&](std::uint16_t ch) { return channel_topic_.count(ch) > 0; });
  });
  if (parts <= 1 || !all_known) {
    return MessageSource::readMessagesInParts(wanted, fn, 1, progress, cancel);
  }

  // Runs of chunks of about equal bytes (a chunk's bytes are about its work).
  std::uint64_t total = 0;
  for (const WantedChunk& w : todo) total += chunks_[w.index].length;
  std::vector<std::size_t> first(parts + 1, todo.size());
  first[0] = 0;
  std::uint64_t seen = 0;
  std::size_t p = 1;
  for (std::size_t k = 0; k < todo.size() && p < parts; ++k) {
    seen += chunks_[todo[k].index].length;
    if (seen * parts >= total * p) first[p++] = k + 1;
  }

  struct Part {
    Walk walk;
    MessageFn fn;
    std::vector<std::string> damage;
    std::vector<std::byte> buffer;
    std::exception_ptr failure;
  };
  std::vector<Part> state(parts);
  std::atomic<std::size_t> done{0};
  std::atomic<bool> stop{false};
  const auto bytes = file_->bytes();
  const auto readPart = [&](std::size_t part) {
    Part& s = state[part];
    s.fn = [&fn, part](const BagMessage& m) { fn(part, m); };
    s.walk.wanted = &wanted;
    s.walk.fn = &s.fn;
    s.walk.cancel = cancel;
    s.walk.damage = &s.damage;
    try {
      for (std::size_t k = first[part]; k < first[part + 1] && !stop.load(); ++k) {
        if (cancel && cancel->load()) throw Error(name_ + ": cancelled");
        const ChunkIndex& ci = chunks_[todo[k].index];
        std::span<const std::byte> plain;
        const std::string damage = unpackWanted(todo[k], s.buffer, plain);
        if (!damage.empty()) {
          addDamage(s.walk, ci.offset, damage);
        } else {
          walkRecords(plain, ci.offset, true, s.walk);
        }
        file_->release(bytes.subspan(ci.offset, ci.length));
        ++done;
        if (part == 0 && progress) {
          progress(static_cast<double>(done.load()) / static_cast<double>(todo.size()));
        }
      }
    } catch (...) {
      s.failure = std::current_exception();
      stop = true;
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t q = 1; q < parts; ++q) threads.emplace_back(readPart, q);
  readPart(0);
  for (std::thread& t : threads) t.join();
  for (Part& s : state) {
    if (s.failure) std::rethrow_exception(s.failure);
  }
  std::vector<std::uint64_t> counts;
  for (Part& s : state) {
    damage_.insert(damage_.end(), s.damage.begin(), s.damage.end());
    counts.push_back(s.walk.number);
  }
  if (progress) progress(1.0);
  return counts;
}

}  // namespace apfm::bag
