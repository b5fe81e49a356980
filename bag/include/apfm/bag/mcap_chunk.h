#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

struct ZSTD_CCtx_s;

namespace apfm::bag {

/// One MCAP chunk being filled with message records, and sealed into the bytes the file holds:
/// the zstd chunk record and its message index records (https://mcap.dev/spec). A chunk needs
/// nothing of the file it goes in, so chunks may be filled and sealed on many threads at once
/// and handed to McapWriter::addChunk in order; McapWriter fills its own chunks the same way.
/// Sealing keeps every buffer (and the zstd context), so a chunk reused for chunk after chunk
/// allocates nothing once it has grown.
class McapChunk {
 public:
  /// A sealed chunk, ready to be written as it is.
  struct Sealed {
    std::string bytes;                ///< the chunk record, then one message index record a channel
    std::uint32_t crc = 0;            ///< CRC-32 of `bytes` (for the data section's CRC)
    std::uint64_t record_length = 0;  ///< bytes of the chunk record; its indexes follow
    std::uint64_t start_time = 0, end_time = 0;  ///< of its messages (ns)
    std::uint64_t uncompressed_size = 0, compressed_size = 0;
    /// Per channel (ascending): where its message index record starts in `bytes`.
    std::vector<std::pair<std::uint16_t, std::uint64_t>> index_offsets;
    /// Per channel (ascending): how many messages the chunk holds.
    std::vector<std::pair<std::uint16_t, std::uint64_t>> counts;
  };

  /// An empty chunk that will be compressed at zstd's `zstd_level`.
  explicit McapChunk(int zstd_level);
  ~McapChunk();
  McapChunk(McapChunk&&) noexcept;
  McapChunk& operator=(McapChunk&&) noexcept;

  /// A message record (times in ns; `sequence` as the channel counts it).
  void addMessage(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                  std::uint64_t publish_time_ns, std::string_view data);
  /// Room for `bytes` of message records, paged in only as they are filled: a chunk that
  /// grows by doubling would page in its earlier, smaller buffers too.
  void reserve(std::size_t bytes) { records_.reserve(bytes); }
  bool empty() const { return records_.empty(); }
  /// Bytes of message records so far (the uncompressed size).
  std::size_t size() const { return records_.size(); }

  /// Compresses the records into `out` (whose buffers are reused) and empties the chunk for
  /// the next. Throws apfm::Error "zstd compression failed: ..." (the chunk is emptied then
  /// too). The chunk must not be empty.
  void seal(Sealed& out);

 private:
  struct FreeContext {
    void operator()(ZSTD_CCtx_s* ctx) const;
  };

  int level_;
  std::unique_ptr<ZSTD_CCtx_s, FreeContext> ctx_;
  std::string records_;
  /// Per channel, the (log time, offset in records_) of each message.
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index_;
  std::uint64_t start_time_ = 0, end_time_ = 0;
};

}  // namespace apfm::bag
