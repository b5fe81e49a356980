#include "apfm/bag/mcap_writer.h"

#include <gtest/gtest.h>
#include <zlib.h>
#include <zstd.h>

#include <filesystem>
#include <future>

#include "apfm/error.h"
#include "mcap_file.h"
#include "temp_files.h"

namespace apfm::bag {
namespace {

using test::le;
using test::McapRecord;
using test::str;

std::uint32_t crcOf(const std::string& bytes, std::size_t from, std::size_t to) {
  return static_cast<std::uint32_t>(::crc32(0, reinterpret_cast<const Bytef*>(bytes.data() + from),
                                            static_cast<uInt>(to - from)));
}

std::string writeSmallFile(const std::string& path, std::size_t chunk_bytes) {
  McapWriter::Options options;
  options.library = "test-lib";
  options.chunk_bytes = chunk_bytes;
  McapWriter w(path, options);
  const auto schema = w.addSchema("pkg/msg/T", "ros2msg", "int32 a\n");
  const auto channel = w.addChannel("/t", "cdr", schema, {{"k", "v"}});
  w.addMessage(channel, 20, 20, "first");
  w.addMessage(channel, 10, 11, "second");
  w.addMetadata("apfm", {{"meta", "{}"}});
  w.addMessage(channel, 30, 30, "third");
  w.close();
  return apfm::bag::test::readBytes(path);
}

const std::string kMagic("\x89MCAP0\r\n", 8);

TEST(McapWriter, FileIsMagicRecordsAndFooterWithBothCrcs) {
  apfm::test::TempDir dir;
  const std::string bytes = writeSmallFile(dir.file("a.mcap"), 1 << 20);
  ASSERT_GT(bytes.size(), 16u);
  EXPECT_EQ(bytes.substr(0, 8), kMagic);
  EXPECT_EQ(bytes.substr(bytes.size() - 8), kMagic);

  const std::vector<McapRecord> recs = test::records(bytes);
  std::vector<int> opcodes;
  for (const auto& r : recs) opcodes.push_back(r.opcode);
  // Header, schema, channel, chunk + its index (the metadata closes it), metadata, chunk +
  // index, data end; summary: schema, channel, statistics, metadata index, 2 chunk indexes;
  // summary offsets for those 5 groups; footer.
  const std::vector<int> want = {0x01, 0x03, 0x04, 0x06, 0x07, 0x0C, 0x06, 0x07, 0x0F, 0x03, 0x04,
                                 0x0B, 0x0D, 0x08, 0x08, 0x0E, 0x0E, 0x0E, 0x0E, 0x0E, 0x02};
  ASSERT_EQ(opcodes, want);

  std::size_t at = 0;
  EXPECT_EQ(str(recs[0].content, at), "ros2");
  EXPECT_EQ(str(recs[0].content, at), "test-lib");

  // Data end: the CRC of everything before it.
  const McapRecord& data_end = recs[8];
  EXPECT_EQ(le<std::uint32_t>(data_end.content, 0), crcOf(bytes, 0, data_end.offset));

  // Footer: summary start (the record after data end), summary offsets start, summary CRC of
  // everything from the summary to the footer's own CRC.
  const McapRecord& footer = recs.back();
  const auto summary_start = le<std::uint64_t>(footer.content, 0);
  const auto offsets_start = le<std::uint64_t>(footer.content, 8);
  EXPECT_EQ(summary_start, recs[9].offset);
  EXPECT_EQ(offsets_start, recs[15].offset);
  EXPECT_EQ(le<std::uint32_t>(footer.content, 16),
            crcOf(bytes, summary_start, footer.offset + 9 + 16));

  // Each summary offset names a group of records of its opcode.
  for (std::size_t i = 15; i < 20; ++i) {
    const std::uint8_t group = static_cast<std::uint8_t>(recs[i].content[0]);
    const auto start = le<std::uint64_t>(recs[i].content, 1);
    const auto length = le<std::uint64_t>(recs[i].content, 9);
    std::uint64_t covered = 0;
    for (const auto& r : recs) {
      if (r.offset >= start && r.offset < start + length) {
        EXPECT_EQ(r.opcode, group);
        covered += 9 + r.content.size();
      }
    }
    EXPECT_EQ(covered, length);
  }
}

TEST(McapWriter, ChunksDecompressToTheirMessagesAndTheIndexesPointAtThem) {
  apfm::test::TempDir dir;
  const std::string bytes = writeSmallFile(dir.file("a.mcap"), 1 << 20);
  const std::vector<McapRecord> recs = test::records(bytes);
  const McapRecord& chunk = recs[3];
  const auto start_time = le<std::uint64_t>(chunk.content, 0);
  const auto end_time = le<std::uint64_t>(chunk.content, 8);
  const auto size = le<std::uint64_t>(chunk.content, 16);
  const auto crc = le<std::uint32_t>(chunk.content, 24);
  std::size_t at = 28;
  EXPECT_EQ(str(chunk.content, at), "zstd");
  const auto compressed = le<std::uint64_t>(chunk.content, at);
  ASSERT_EQ(at + 8 + compressed, chunk.content.size());
  std::string plain(size, '\0');
  ASSERT_EQ(ZSTD_decompress(plain.data(), size, chunk.content.data() + at + 8, compressed), size);
  EXPECT_EQ(crcOf(plain, 0, plain.size()), crc);
  EXPECT_EQ(start_time, 10u);  // the smallest log time, though it came second
  EXPECT_EQ(end_time, 20u);

  // The message index: (log time, offset in the uncompressed chunk) per message of channel 0.
  const McapRecord& index = recs[4];
  EXPECT_EQ(le<std::uint16_t>(index.content, 0), 0u);
  ASSERT_EQ(le<std::uint32_t>(index.content, 2), 32u);
  const std::vector<McapRecord> inner = test::records(plain, 0, plain.size());
  ASSERT_EQ(inner.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const auto time = le<std::uint64_t>(index.content, 6 + 16 * i);
    const auto offset = le<std::uint64_t>(index.content, 14 + 16 * i);
    EXPECT_EQ(offset, inner[i].offset);
    EXPECT_EQ(inner[i].opcode, 0x05);
    EXPECT_EQ(le<std::uint64_t>(inner[i].content, 6), time);  // channel, sequence, log time
    EXPECT_EQ(le<std::uint32_t>(inner[i].content, 2), i);     // sequence counts per channel
  }
  EXPECT_EQ(inner[1].content.substr(22), "second");
  EXPECT_EQ(le<std::uint64_t>(inner[1].content, 14), 11u);  // publish time

  // The chunk index in the summary says where the chunk and its message index are.
  const McapRecord& chunk_index = recs[13];
  EXPECT_EQ(le<std::uint64_t>(chunk_index.content, 16), chunk.offset);
  EXPECT_EQ(le<std::uint64_t>(chunk_index.content, 24), 9 + chunk.content.size());
  ASSERT_EQ(le<std::uint32_t>(chunk_index.content, 32), 10u);  // one (u16, u64) pair
  EXPECT_EQ(le<std::uint64_t>(chunk_index.content, 38), index.offset);
  EXPECT_EQ(le<std::uint64_t>(chunk_index.content, 46), 9 + index.content.size());
}

TEST(McapWriter, StatisticsAndMetadataIndexCountWhatWasWritten) {
  apfm::test::TempDir dir;
  const std::string bytes = writeSmallFile(dir.file("a.mcap"), 1 << 20);
  const std::vector<McapRecord> recs = test::records(bytes);
  const std::string& stats = recs[11].content;
  EXPECT_EQ(le<std::uint64_t>(stats, 0), 3u);   // messages
  EXPECT_EQ(le<std::uint16_t>(stats, 8), 1u);   // schemas
  EXPECT_EQ(le<std::uint32_t>(stats, 10), 1u);  // channels
  EXPECT_EQ(le<std::uint32_t>(stats, 14), 0u);  // attachments
  EXPECT_EQ(le<std::uint32_t>(stats, 18), 1u);  // metadata
  EXPECT_EQ(le<std::uint32_t>(stats, 22), 2u);  // chunks
  EXPECT_EQ(le<std::uint64_t>(stats, 26), 10u);
  EXPECT_EQ(le<std::uint64_t>(stats, 34), 30u);
  EXPECT_EQ(le<std::uint32_t>(stats, 42), 10u);
  EXPECT_EQ(le<std::uint64_t>(stats, 48), 3u);  // channel 0's messages

  const McapRecord& metadata = recs[5];
  const std::string& index = recs[12].content;
  EXPECT_EQ(le<std::uint64_t>(index, 0), metadata.offset);
  EXPECT_EQ(le<std::uint64_t>(index, 8), 9 + metadata.content.size());
  std::size_t at = 16;
  EXPECT_EQ(str(index, at), "apfm");
  at = 0;
  EXPECT_EQ(str(metadata.content, at), "apfm");
  EXPECT_EQ(le<std::uint32_t>(metadata.content, at), 4u + 4 + 4 + 2);
}

TEST(McapWriter, SmallChunksSplitTheMessages) {
  apfm::test::TempDir dir;
  const std::string bytes = writeSmallFile(dir.file("a.mcap"), 1);
  int chunks = 0, indexes = 0;
  for (const auto& r : test::records(bytes)) {
    chunks += r.opcode == 0x06;
    indexes += r.opcode == 0x08;
  }
  EXPECT_EQ(chunks, 3);
  EXPECT_EQ(indexes, 3);
}

TEST(McapWriter, NothingIsThereUntilCloseAndAnAbandonedWriterLeavesNothing) {
  apfm::test::TempDir dir;
  const std::string path = dir.file("a.mcap");
  {
    McapWriter w(path, {});
    w.addChannel("/t", "json", 0);
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// The same messages, once through the writer's own chunks and once through chunks filled and
// sealed on other threads: the files are the same bytes (records, indexes, statistics, CRCs).
TEST(McapWriter, ChunksSealedOnOtherThreadsAreTheWritersOwn) {
  apfm::test::TempDir dir;
  constexpr std::size_t kPerChunk = 4;
  const auto payload = [](std::size_t i) { return "message " + std::to_string(100 + i); };
  // Every message record is the same size, so the writer's chunks hold kPerChunk each.
  const std::size_t record = 1 + 8 + 2 + 4 + 8 + 8 + payload(0).size();
  McapWriter::Options options;
  options.chunk_bytes = kPerChunk * record;
  const auto open = [&](McapWriter& w) {
    const auto schema = w.addSchema("pkg/msg/T", "ros2msg", "string a\n");
    w.addChannel("/a", "cdr", schema);
    w.addChannel("/b", "cdr", schema);
  };
  constexpr std::size_t kMessages = 22;  // 5 full chunks and a short one
  {
    McapWriter w(dir.file("own.mcap"), options);
    open(w);
    for (std::size_t i = 0; i < kMessages; ++i) {
      w.addMessage(static_cast<std::uint16_t>(i % 3 == 0), 1000 + 10 * i, 1000 + 10 * i,
                   payload(i));
    }
    w.addMetadata("apfm", {{"meta", "{}"}});
    w.close();
  }
  {
    McapWriter w(dir.file("sealed.mcap"), options);
    open(w);
    std::vector<std::future<McapChunk::Sealed>> sealed;
    std::uint32_t sequences[2] = {0, 0};
    for (std::size_t first = 0; first < kMessages; first += kPerChunk) {
      McapChunk chunk(options.zstd_level);
      for (std::size_t i = first; i < std::min(kMessages, first + kPerChunk); ++i) {
        const auto channel = static_cast<std::uint16_t>(i % 3 == 0);
        chunk.addMessage(channel, sequences[channel]++, 1000 + 10 * i, 1000 + 10 * i, payload(i));
      }
      sealed.push_back(std::async(std::launch::async, [c = std::move(chunk)]() mutable {
        McapChunk::Sealed out;
        c.seal(out);
        return out;
      }));
    }
    for (auto& s : sealed) w.addChunk(s.get());
    w.addMetadata("apfm", {{"meta", "{}"}});
    w.close();
  }
  const std::string own = test::readBytes(dir.file("own.mcap"));
  EXPECT_EQ(own, test::readBytes(dir.file("sealed.mcap")));
  int chunks = 0;
  for (const auto& r : test::records(own)) chunks += r.opcode == 0x06;
  EXPECT_EQ(chunks, 6);
}

TEST(McapWriter, AChunkOnAnUnknownChannelIsAnError) {
  apfm::test::TempDir dir;
  McapWriter w(dir.file("a.mcap"), {});
  w.addChannel("/t", "json", 0);
  McapChunk chunk(1);
  chunk.addMessage(1, 0, 5, 5, "x");
  McapChunk::Sealed sealed;
  chunk.seal(sealed);
  EXPECT_TRUE(chunk.empty());
  EXPECT_THROW(w.addChunk(sealed), apfm::Error);
}

TEST(McapWriter, AMessageOnAnUnknownChannelIsAnError) {
  apfm::test::TempDir dir;
  McapWriter w(dir.file("a.mcap"), {});
  EXPECT_THROW(w.addMessage(0, 0, 0, "x"), apfm::Error);
}

}  // namespace
}  // namespace apfm::bag
