#pragma once

#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "apfm/atomic_file_writer.h"
#include "apfm/bag/mcap_chunk.h"

namespace apfm::bag {

/// Writes an MCAP file (https://mcap.dev/spec) as it goes, through an AtomicFileWriter: the
/// header, then schemas and channels as they are added, messages gathered into zstd chunks of
/// about `chunk_bytes` each (every chunk followed by its message indexes), metadata records; and
/// at close() the data end record with the data section's CRC, the summary (schemas, channels,
/// statistics, metadata index, chunk indexes), the summary offsets, the footer with the summary's
/// CRC and the closing magic. Memory holds two chunks and the summary, never the whole file: a
/// full chunk is compressed (and its CRC taken) on a thread of its own while the next one fills,
/// and written when that one is full (or a record outside chunks comes, or close()). Chunks
/// filled and sealed elsewhere (on many threads: McapChunk) are written with addChunk. A writer
/// destroyed before close() leaves no file (and an existing one as it was).
class McapWriter {
 public:
  struct Options {
    std::string profile = "ros2";
    std::string library = "apfm-plotter";
    std::size_t chunk_bytes = 1 << 20;  ///< uncompressed size at which a chunk is written
    /// zstd's level 18 (its optimal parser) finds what float32 fields and ranges share (their
    /// sign and exponent bytes): 9 % smaller than level 3, where levels 4 to 17 gain under 2 %;
    /// it costs about 0.2 s of CPU a MB of messages, which a recording kept for good is worth
    /// (a solved bag, hundreds of MB at once, is written at level -3: writeResolvedRecording).
    int zstd_level = 18;
  };

  /// Opens the temporary file beside `path` and writes the magic and the header. Throws
  /// apfm::Error "<path>: ...".
  McapWriter(std::string path, Options options);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// A schema record (returns its id, from 1). `data` is the definition text.
  std::uint16_t addSchema(std::string_view name, std::string_view encoding, std::string_view data);
  /// A channel record (returns its id, from 0) on `schema_id` (0: no schema).
  std::uint16_t addChannel(std::string_view topic, std::string_view message_encoding,
                           std::uint16_t schema_id,
                           const std::map<std::string, std::string>& metadata = {});
  /// One message (into the current chunk). Times are nanoseconds.
  void addMessage(std::uint16_t channel_id, std::uint64_t log_time_ns,
                  std::uint64_t publish_time_ns, std::string_view data);
  /// A chunk sealed elsewhere, written now (after the messages added so far) and indexed in the
  /// summary like the writer's own; its messages count in the statistics. Their sequence
  /// numbers are the caller's. Throws apfm::Error for a channel not added here.
  void addChunk(const McapChunk::Sealed& chunk);
  /// A metadata record, indexed in the summary.
  void addMetadata(std::string_view name, const std::map<std::string, std::string>& entries);
  /// Writes the open chunk, the summary and the footer, and gives the file its path.
  void close();

 private:
  struct ChunkIndex {
    std::uint64_t start_time = 0, end_time = 0, offset = 0, length = 0;
    std::vector<std::pair<std::uint16_t, std::uint64_t>> index_offsets;
    std::uint64_t index_length = 0, compressed_size = 0, uncompressed_size = 0;
  };

  void write(std::string_view bytes);
  void writeRecord(std::uint8_t opcode, std::string_view content);
  /// Hands the open chunk to its sealing thread (after writing the one before).
  void flushChunk();
  /// Writes the chunk being sealed, once sealed.
  void writePendingChunk();
  void writeChunk(const McapChunk::Sealed& chunk);
  std::string summary(std::vector<std::pair<std::uint8_t, std::string>>& groups) const;

  std::string path_;
  Options options_;
  AtomicFileWriter file_;
  std::uint64_t offset_ = 0;    ///< bytes written so far
  std::uint32_t data_crc_ = 0;  ///< CRC-32 of those bytes
  std::string schemas_;         ///< the schema records, again for the summary
  std::string channels_;        ///< the channel records, likewise
  std::uint16_t schema_count_ = 0;
  std::uint16_t channel_count_ = 0;
  std::string record_;  ///< the record being built (one buffer for all)

  McapChunk chunk_;           ///< the open chunk
  McapChunk sealing_;         ///< the full chunk its thread is sealing, while pending_
  McapChunk::Sealed sealed_;  ///< what that thread makes of it

  std::vector<ChunkIndex> chunks_;
  std::string metadata_index_;  ///< the metadata index records
  std::uint32_t metadata_count_ = 0;
  std::uint64_t message_count_ = 0;
  std::uint64_t start_time_ = 0, end_time_ = 0;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequences_;
  bool closed_ = false;
  /// The sealing thread (last: destroying it waits for the thread, which uses the two above).
  std::optional<std::future<void>> pending_;
};

}  // namespace apfm::bag
