#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "apfm/bag/message_source.h"

namespace apfm::bag {

class ByteCursor;
class FileBytes;

/// Reads an MCAP file (https://mcap.dev/spec) written by hand on the spec: header, footer,
/// schemas, channels, messages, chunks (uncompressed, zstd, lz4 frames), message and chunk
/// indexes, statistics, summary offsets, metadata; attachments and unknown opcodes are skipped,
/// and records longer than the fields it knows are read for those fields. CRCs are checked
/// wherever they are not 0.
///
/// A file with a valid summary is read through it: info() from its statistics and channels
/// (no message is touched), messages chunk by chunk through the chunk indexes, skipping chunks
/// that hold none of the wanted channels. A file without a summary, or whose summary is damaged,
/// is read by a linear scan of its data section. Damage (a chunk whose CRC fails or that does
/// not decompress, a record that runs past the end) is skipped and listed in damage() with its
/// byte offset.
class McapReader : public MessageSource {
 public:
  /// Maps and opens `path`. Throws apfm::Error "<path>: not an MCAP file" and the like.
  explicit McapReader(const std::string& path);
  /// Opens bytes already in memory (a decompressed `.mcap.zstd`); `name` names them in messages.
  McapReader(const std::string& name, FileBytes bytes);
  ~McapReader() override;

  const BagInfo& info() const override;
  void readMessages(const std::vector<bool>& wanted, const MessageFn& fn,
                    const ProgressFn& progress, const std::atomic<bool>* cancel) override;
  /// An indexed file's wanted chunks cut into `parts` runs of about equal bytes, each read on a
  /// thread of its own; an unindexed file (or one of a few chunks) reads as one part.
  std::vector<std::uint64_t> readMessagesInParts(const std::vector<bool>& wanted,
                                                 const PartMessageFn& fn, std::size_t parts,
                                                 const ProgressFn& progress,
                                                 const std::atomic<bool>* cancel) override;

  /// The metadata records: name -> key -> value.
  const std::map<std::string, std::map<std::string, std::string>>& metadata() const;
  /// The header's profile ("ros2" for rosbag2) and library.
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  /// True when the file was read through its summary.
  bool indexed() const { return indexed_; }
  /// The schema data (a ros2msg definition text, ...) of topic `topic` (indexes
  /// info().topics); empty when its channel has no schema.
  const std::string& schemaData(std::size_t topic) const;

 private:
  struct ChunkIndex {
    std::uint64_t start_time = 0;
    std::uint64_t offset = 0;
    std::uint64_t length = 0;
    std::vector<std::uint16_t> channels;
  };
  struct Walk;
  /// A chunk that holds a wanted channel, with its record's content (found: the index points at
  /// a chunk record).
  struct WantedChunk {
    std::size_t index = 0;
    std::span<const std::byte> content;
    bool found = false;
  };
  /// Merges repeated chunk indexes and drops overlapping ones (damage), leaving chunks_ in
  /// offset order.
  void dropRepeatedChunks();
  std::vector<WantedChunk> wantedChunks(const std::vector<bool>& wanted) const;
  /// unpackChunk of a wanted chunk, or the damage of an index that points at none: the one
  /// step both ways of reading chunks take (any thread).
  static std::string unpackWanted(const WantedChunk& chunk, std::vector<std::byte>& buffer,
                                  std::span<const std::byte>& plain);

  void open();
  bool readSummary(std::uint64_t summary_start, std::uint64_t footer_pos);
  void linearScan(Walk& walk);
  void walkRecords(std::span<const std::byte> bytes, std::uint64_t base, bool in_chunk, Walk& walk);
  void readChunk(std::span<const std::byte> content, std::uint64_t offset, Walk& walk);
  /// A chunk record's content made its records: decompressed into `buffer` (or, uncompressed,
  /// pointed at in place) and its CRC checked. Returns the damage (empty: `plain` holds the
  /// records). Touches no member, so the next chunk is unpacked on a thread of its own while
  /// this one is walked.
  static std::string unpackChunk(std::span<const std::byte> content, std::vector<std::byte>& buffer,
                                 std::span<const std::byte>& plain);
  /// A schema record's content (after the opcode and length), into schemas_.
  void readSchema(ByteCursor& r);
  void addChannel(std::uint16_t id, std::uint16_t schema_id, const std::string& topic);
  void addDamage(std::uint64_t offset, const std::string& what);
  /// The same into the walk's own list, where it has one (a part read on its thread).
  void addDamage(Walk& walk, std::uint64_t offset, const std::string& what);

  std::string name_;
  std::unique_ptr<FileBytes> file_;
  std::string profile_, library_;
  bool indexed_ = false;
  BagInfo info_;
  struct Schema {
    std::string name;
    std::string data;
  };
  std::unordered_map<std::uint16_t, Schema> schemas_;
  std::unordered_map<std::uint16_t, std::size_t> channel_topic_;
  std::unordered_map<std::string, std::size_t> topic_by_name_;  ///< into info_.topics
  std::vector<std::string> topic_schema_data_;                  // by topic, as info_.topics
  std::map<std::string, std::map<std::string, std::string>> metadata_;
  std::vector<std::byte> chunk_buffer_;
  std::vector<std::byte> next_chunk_buffer_;  ///< the chunk unpacked while one is walked
  std::mutex records_mutex_;  ///< schema and channel records met by parts read at once
  bool scanned_ = false;      // a linear scan has filled info_ and metadata_
  std::vector<ChunkIndex> chunks_;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> metadata_records_;  // offset, length
};

}  // namespace apfm::bag
