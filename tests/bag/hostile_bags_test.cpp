// The second attack's bags (issue 29), each made here, small, and read in a child process under
// a 2 GB address-space limit: duplicate chunk indexes, decompression bombs (chunks, whole files,
// sqlite values, zstd messages), many undecodable messages, bad scans among good ones, stamps at
// the ends of int64, FIFOs and paths out of a bag folder, recordings too large for JSON.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "../support/address_limit.h"
#include "apfm/bag/recording_file.h"
#include "apfm/bag/run_reader.h"
#include "apfm/bag/storage.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/parameters.h"
#include "cdr_builder.h"
#include "mcap_builder.h"
#include "sqlite_bag_fixture.h"

namespace apfm::bag {
namespace {

namespace fs = std::filesystem;
using test::McapBuilder;
using testing::HasSubstr;
using testing::Not;

constexpr std::uint16_t kScanChannel = 1;

class HostileBags : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("hostile_bags_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

/// A LaserScan of `beams` beams; `noisy`: every 500th range random, so that a long scan
/// compresses like a real one (hundreds to one), not like zeros.
std::string scan(std::int32_t sec, std::size_t beams, float increment = 0.01f, bool noisy = false) {
  std::vector<float> ranges(beams, 1.0f);
  if (noisy) {
    std::mt19937 gen(static_cast<unsigned>(sec));
    std::uniform_real_distribution<float> r(0.2f, 9.0f);
    for (std::size_t i = 0; i < beams; i += 500) ranges[i] = r(gen);
  }
  return McapBuilder::bytes(test::laserScanCdr(false, false, sec, 0, -1.0f, increment, ranges));
}

/// Schema and channel records of a /scan LaserScan channel.
std::string scanChannel() {
  return McapBuilder::schema(1, "sensor_msgs/msg/LaserScan") +
         McapBuilder::channel(kScanChannel, 1, "/scan");
}

std::string zstdOf(const std::string& plain) {
  std::string out(ZSTD_compressBound(plain.size()), '\0');
  out.resize(ZSTD_compress(out.data(), out.size(), plain.data(), plain.size(), 3));
  return out;
}

/// `bytes` zero bytes, zstd-compressed (a bomb: a few kB per hundred MB).
std::string zstdZeros(std::uint64_t bytes) {
  ZSTD_CCtx* ctx = ZSTD_createCCtx();
  ZSTD_CCtx_setPledgedSrcSize(ctx, bytes);
  const std::string zeros(1 << 20, '\0');
  std::string out;
  std::string buf(ZSTD_CStreamOutSize(), '\0');
  for (std::uint64_t left = bytes; left > 0;) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, zeros.size()));
    left -= n;
    ZSTD_inBuffer in{zeros.data(), n, 0};
    const ZSTD_EndDirective mode = left == 0 ? ZSTD_e_end : ZSTD_e_continue;
    std::size_t remaining = 1;
    while (in.pos < in.size || (mode == ZSTD_e_end && remaining != 0)) {
      ZSTD_outBuffer o{buf.data(), buf.size(), 0};
      remaining = ZSTD_compressStream2(ctx, &o, &in, mode);
      out.append(buf.data(), o.pos);
    }
  }
  ZSTD_freeCCtx(ctx);
  return out;
}

std::string randomBytes(std::size_t n) {
  std::mt19937 gen(29);
  std::string out(n, '\0');
  for (char& c : out) c = static_cast<char>(gen() & 0xFF);
  return out;
}

/// loadRun's frames, or its error.
std::string framesOrError(const std::string& file, std::size_t* frames,
                          std::vector<std::string>* warnings = nullptr) {
  try {
    const Run run = loadRun(file);
    *frames = run.frames.size();
    if (warnings) *warnings = run.warnings;
    return "";
  } catch (const Error& e) {
    return e.what();
  }
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST_F(HostileBags, AChunkIndexedTwentyThousandTimesIsReadOnce) {
  McapBuilder b;
  std::string records = scanChannel();
  for (int i = 0; i < 100; ++i) records += McapBuilder::message(kScanChannel, 1000 + i, scan(i, 8));
  b.chunk(records, records.size(), "");
  std::string summary = scanChannel() + McapBuilder::statistics(100, kScanChannel, 100);
  for (int i = 0; i < 20000; ++i) summary += McapBuilder::chunkIndex(b.chunks()[0], kScanChannel);
  // And one that overlaps it, starting inside it.
  summary += McapBuilder::chunkIndex({b.chunks()[0].offset + 9, 100}, kScanChannel);
  const std::string file = path("indexed.mcap");
  McapBuilder::write(file, b.finish(summary));
  const std::string problem = ::apfm::test::inLimitedChild([&]() -> std::string {
    std::size_t frames = 0;
    std::vector<std::string> warnings;
    if (std::string e = framesOrError(file, &frames, &warnings); !e.empty()) return e;
    if (frames != 100) return "frames: " + std::to_string(frames);
    const std::string w = joined(warnings);
    if (w.find("19999 chunk indexes repeat another") == std::string::npos ||
        w.find("1 chunk indexes overlap") == std::string::npos) {
      return "warnings: " + w;
    }
    return "";
  });
  EXPECT_EQ(problem, "");
}

TEST_F(HostileBags, ChunksThatClaimGigabytesAllocateNothingForTheClaim) {
  McapBuilder b;
  std::string good = scanChannel() + McapBuilder::message(kScanChannel, 1, scan(1, 8));
  b.chunk(good, good.size(), "");
  // 600 KB: 4096 times it passes 2 GiB, so that only the 256 MiB bound refuses the claim.
  const std::string noise = randomBytes(600 << 10);
  // Random bytes claiming 2 GiB, four times, zstd and lz4; and a real bomb (zeros) of 200 MiB.
  for (int i = 0; i < 4; ++i) b.chunk(noise, std::uint64_t{2} << 30, i % 2 ? "lz4" : "zstd");
  b.chunk(zstdZeros(200u << 20), 200u << 20, "zstd");
  std::string summary = scanChannel() + McapBuilder::statistics(1, kScanChannel, 1);
  for (const auto& c : b.chunks()) summary += McapBuilder::chunkIndex(c, kScanChannel);
  const std::string unfinished = b.unfinished();
  const std::string indexed = path("bombs.mcap"), linear = path("bombs_linear.mcap");
  McapBuilder::write(indexed, b.finish(summary));
  McapBuilder::write(linear, unfinished);
  ASSERT_LT(fs::file_size(indexed), 3u << 20);
  for (const std::string& file : {indexed, linear}) {
    const std::string problem = ::apfm::test::inLimitedChild([&]() -> std::string {
      std::string warning;
      const auto info = inspectBag(file, &warning);  // `inspect`: the linear scan counts
      if (!info || info->messages != 1) return "inspect: " + warning;
      std::size_t frames = 0;
      std::vector<std::string> warnings;
      if (std::string e = framesOrError(file, &frames, &warnings); !e.empty()) return e;
      if (frames != 1) return "frames: " + std::to_string(frames);
      if (joined(warnings).find("more than is believable") == std::string::npos) {
        return "warnings: " + joined(warnings);
      }
      return "";
    });
    EXPECT_EQ(problem, "") << file;
  }
}

TEST_F(HostileBags, AWholeFileBombIsRefusedWithItsBound) {
  // FILE mode: a .zstd whose MCAP would be 1 GiB in memory.
  McapBuilder b;
  const std::string head = b.unfinished();
  const std::string file = path("bomb.mcap.zstd");
  {
    // The MCAP's header, then a gigabyte of zeros (one private record), compressed.
    ZSTD_CCtx* ctx = ZSTD_createCCtx();
    std::ofstream out(file, std::ios::binary);
    std::string buf(ZSTD_CStreamOutSize(), '\0');
    const std::string zeros(1 << 20, '\0');
    const auto put = [&](const std::string& part, ZSTD_EndDirective mode) {
      ZSTD_inBuffer in{part.data(), part.size(), 0};
      std::size_t remaining = 1;
      while (in.pos < in.size || (mode == ZSTD_e_end && remaining != 0)) {
        ZSTD_outBuffer o{buf.data(), buf.size(), 0};
        remaining = ZSTD_compressStream2(ctx, &o, &in, mode);
        out.write(buf.data(), static_cast<std::streamsize>(o.pos));
      }
    };
    put(head + std::string(1, '\x80') + McapBuilder::u64(std::uint64_t{1} << 30), ZSTD_e_continue);
    for (int i = 0; i < 1024; ++i) put(zeros, i == 1023 ? ZSTD_e_end : ZSTD_e_continue);
    ZSTD_freeCCtx(ctx);
  }
  const std::string problem = ::apfm::test::inLimitedChild([&]() -> std::string {
    std::size_t frames = 0;
    const std::string e = framesOrError(file, &frames);
    if (e.find("512 MiB") == std::string::npos) return "not refused with its bound: " + e;
    return "";
  });
  EXPECT_EQ(problem, "");
}

TEST_F(HostileBags, AScanOfMoreBeamsThanTheBoundIsSkippedBeforeItIsDecoded) {
  McapBuilder b;
  std::string records = scanChannel() + McapBuilder::message(kScanChannel, 1, scan(1, 8));
  records += McapBuilder::message(kScanChannel, 2, scan(2, 10'000'001, 1e-5f, true));
  records += McapBuilder::message(kScanChannel, 3, scan(3, 8));
  b.chunk(zstdOf(records), records.size(), "zstd");
  const std::string file = path("beams.mcap");
  McapBuilder::write(file, b.finish(""));
  const std::string problem = ::apfm::test::inLimitedChild([&]() -> std::string {
    std::size_t frames = 0;
    std::vector<std::string> warnings;
    if (std::string e = framesOrError(file, &frames, &warnings); !e.empty()) return e;
    if (frames != 2) return "frames: " + std::to_string(frames);
    const std::string w = joined(warnings);
    if (w.find("/scan message 2") == std::string::npos ||
        w.find("more than the 10000000 allowed") == std::string::npos) {
      return "warnings: " + w;
    }
    return "";
  });
  EXPECT_EQ(problem, "");
}

TEST_F(HostileBags, OneBadLaserScanIsSkippedWithItsFileAndNumber) {
  McapBuilder b;
  std::string records = scanChannel();
  records += McapBuilder::message(kScanChannel, 1, scan(1, 8));
  records += McapBuilder::message(kScanChannel, 2, scan(2, 8, std::nanf("")));
  records += McapBuilder::message(kScanChannel, 3, scan(3, 0));
  records += McapBuilder::message(kScanChannel, 4, scan(4, 8));
  b.chunk(records, records.size(), "");
  const std::string file = path("bad_scan.mcap");
  McapBuilder::write(file, b.finish(""));
  std::size_t frames = 0;
  std::vector<std::string> warnings;
  ASSERT_EQ(framesOrError(file, &frames, &warnings), "");
  EXPECT_EQ(frames, 2u);
  const std::string w = joined(warnings);
  EXPECT_THAT(w, HasSubstr(file + ": /scan message 2: angle_increment_deg"));
  EXPECT_THAT(w, HasSubstr("skipped 2 damaged parts"));

  // None left: one line naming the file.
  McapBuilder none;
  std::string bad = scanChannel() + McapBuilder::message(kScanChannel, 1, scan(1, 0));
  none.chunk(bad, bad.size(), "");
  const std::string empty = path("no_scan.mcap");
  McapBuilder::write(empty, none.finish(""));
  const std::string e = framesOrError(empty, &frames);
  EXPECT_THAT(e, HasSubstr(empty + ": no scan loaded from /scan (none decoded)"));
  EXPECT_THAT(e, HasSubstr("no beams"));
}

TEST_F(HostileBags, StampsAtTheEndsOfInt64GiveTimesTheReadersAccept) {
  McapBuilder b;
  std::string records = scanChannel();
  // Header stamps 0: the log times are the stamps.
  const std::int64_t lo = std::numeric_limits<std::int64_t>::min();
  const std::int64_t hi = std::numeric_limits<std::int64_t>::max();
  for (const std::int64_t t : {lo, std::int64_t{-1}, std::int64_t{0}, hi}) {
    records += McapBuilder::message(kScanChannel, static_cast<std::uint64_t>(t), scan(0, 8));
  }
  b.chunk(records, records.size(), "");
  const std::string file = path("stamps.mcap");
  McapBuilder::write(file, b.finish(""));
  const apfm::Run run = loadRun(file);
  ASSERT_EQ(run.frames.size(), 4u);
  double last = -1.0;
  for (const Frame& f : run.frames) {
    ASSERT_TRUE(f.time_s);
    EXPECT_TRUE(std::isfinite(*f.time_s) && *f.time_s >= last) << *f.time_s;
    last = *f.time_s;
  }
  EXPECT_EQ(run.frames.front().time_s, 0.0);
  EXPECT_NEAR(*run.frames.back().time_s, 18446744073.709551615, 1e-3);
  EXPECT_FALSE(run.start_time_ns);
  EXPECT_THAT(joined(run.warnings), HasSubstr("before 1970"));
  // What is written is read back.
  const std::string out = path("stamps.json");
  writeRecording(out, run);
  EXPECT_EQ(loadRun(out).frames.size(), 4u);
}

TEST_F(HostileBags, ManyUndecodableMessagesAreWarnedInLinearTime) {
  McapBuilder b;
  std::string records = scanChannel();
  const std::size_t n = 300'000;  // quadratic de-duplication: hours; linear: a second
  records.reserve(n * 40);
  for (std::size_t i = 0; i < n; ++i) {
    records += McapBuilder::message(kScanChannel, i, std::string("\x00\x01\x00\x00", 4));
  }
  records += McapBuilder::message(kScanChannel, n, scan(1, 8));
  b.chunk(records, records.size(), "");
  const std::string file = path("undecodable.mcap");
  McapBuilder::write(file, b.finish(""));
  std::size_t frames = 0;
  std::vector<std::string> warnings;
  ASSERT_EQ(framesOrError(file, &frames, &warnings), "");
  EXPECT_EQ(frames, 1u);
  EXPECT_THAT(joined(warnings), HasSubstr("skipped 300000 damaged parts"));
}

TEST_F(HostileBags, TensOfThousandsOfChannelsRegisterByName) {
  McapBuilder b;
  std::string records = McapBuilder::schema(1, "sensor_msgs/msg/LaserScan");
  for (std::uint32_t c = 2; c < 65535; ++c) {
    records += McapBuilder::channel(static_cast<std::uint16_t>(c), 1, "/t" + std::to_string(c));
  }
  records += McapBuilder::channel(kScanChannel, 1, "/scan");
  records += McapBuilder::message(kScanChannel, 1, scan(1, 8));
  b.chunk(records, records.size(), "");
  const std::string file = path("channels.mcap");
  McapBuilder::write(file, b.finish(""));
  std::size_t frames = 0;
  ASSERT_EQ(framesOrError(file, &frames), "");  // `/scan` among them
  EXPECT_EQ(frames, 1u);
  try {
    (void)loadRun(file, LoadOptions{{"/nope", ""}, false});
    ADD_FAILURE() << "no topic /nope";
  } catch (const Error& e) {
    // The topics are listed in one short line.
    const std::string what = e.what();
    EXPECT_THAT(what, HasSubstr("no topic /nope in the bag (its topics: /t2 ("));
    EXPECT_THAT(what, HasSubstr(" more"));
    EXPECT_LT(what.size(), 400u);
  }
}

void createTables(sqlite3* db, const std::string& data_column) {
  const std::string sql =
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
      "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
      "INSERT INTO topics VALUES(1, '/scan', 'sensor_msgs/msg/LaserScan', 'cdr', '');"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp "
      "INTEGER NOT NULL, " +
      data_column + ");";
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK)
      << sqlite3_errmsg(db);
}

TEST_F(HostileBags, SqliteValuesAreBoundedBySqliteItself) {
  const std::string file = path("zeroblob.db3");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  createTables(db, "data BLOB GENERATED ALWAYS AS (zeroblob(999000000)) VIRTUAL");
  for (int i = 1; i <= 3; ++i) {
    const std::string sql = "INSERT INTO messages(id, topic_id, timestamp) VALUES(" +
                            std::to_string(i) + ", 1, " + std::to_string(i) + ");";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  }
  sqlite3_close(db);
  ASSERT_LT(fs::file_size(file), 64u << 10);
  const std::string problem = ::apfm::test::inLimitedChild([&]() -> std::string {
    std::size_t frames = 0;
    const std::string e = framesOrError(file, &frames);
    if (e.find("too big") == std::string::npos) return "not refused by the length bound: " + e;
    return "";
  });
  EXPECT_EQ(problem, "");
}

TEST_F(HostileBags, AZstdMessageThatClaimsAGigabyteIsSkipped) {
  const std::string file = path("message_bomb.db3");
  std::vector<test::FixtureMessage> messages;
  // writeSqliteBag compresses each message itself: the bomb is written raw below.
  messages.push_back(
      {1, 1, test::laserScanCdr(false, false, 1, 0, -1.0f, 0.01f, std::vector<float>(8, 1.0f))});
  test::writeSqliteBag(file, 4, {{1, "/scan", "sensor_msgs/msg/LaserScan"}}, messages, true);
  const std::string bomb = zstdZeros(std::uint64_t{1} << 30);
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* insert = nullptr;
  ASSERT_EQ(
      sqlite3_prepare_v2(db, "INSERT INTO messages(topic_id, timestamp, data) VALUES(1, ?, ?)", -1,
                         &insert, nullptr),
      SQLITE_OK);
  for (int i = 0; i < 20; ++i) {
    sqlite3_bind_int64(insert, 1, 100 + i);
    sqlite3_bind_blob(insert, 2, bomb.data(), static_cast<int>(bomb.size()), SQLITE_STATIC);
    ASSERT_EQ(sqlite3_step(insert), SQLITE_DONE);
    sqlite3_reset(insert);
  }
  sqlite3_finalize(insert);
  sqlite3_close(db);
  std::ofstream(path("metadata.yaml"))
      << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: sqlite3\n"
         "  compression_format: zstd\n  compression_mode: MESSAGE\n"
         "  relative_file_paths:\n    - message_bomb.db3\n";
  const std::string problem = ::apfm::test::inLimitedChild([&]() -> std::string {
    std::size_t frames = 0;
    std::vector<std::string> warnings;
    if (std::string e = framesOrError(dir_.string(), &frames, &warnings); !e.empty()) return e;
    if (frames != 1) return "frames: " + std::to_string(frames);
    if (joined(warnings).find("more than is believable") == std::string::npos) {
      return "warnings: " + joined(warnings);
    }
    return "";
  });
  EXPECT_EQ(problem, "");
}

TEST_F(HostileBags, FifosAndPathsOutOfTheFolderAreRefusedNotWaitedOn) {
  McapBuilder b;
  std::string records = scanChannel() + McapBuilder::message(kScanChannel, 1, scan(1, 8));
  b.chunk(records, records.size(), "");
  McapBuilder::write(path("good.mcap"), b.finish(""));
  ASSERT_EQ(::mkfifo(path("pipe.mcap").c_str(), 0600), 0);
  const auto metadata = [&](const std::string& listed) {
    fs::remove(path("metadata.yaml"));
    std::ofstream(path("metadata.yaml"))
        << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n"
           "  relative_file_paths: [" +
               listed + "]\n";
  };
  const auto errorOf = [&](const std::string& bag) {
    const std::string problem = ::apfm::test::inLimitedChild(
        [&]() -> std::string {
          std::size_t frames = 0;
          return "ERROR " + framesOrError(bag, &frames);
        },
        120);
    return problem;
  };
  metadata("pipe.mcap");
  EXPECT_THAT(errorOf(dir_.string()), HasSubstr("pipe.mcap: not a regular file"));
  metadata("../../../../../../../../etc/passwd");
  EXPECT_THAT(errorOf(dir_.string()), HasSubstr("a path out of the folder"));
  metadata("/etc/passwd");
  EXPECT_THAT(errorOf(dir_.string()), HasSubstr("an absolute path"));
  fs::create_symlink("/etc", dir_ / "etc");
  metadata("etc/passwd");
  EXPECT_THAT(errorOf(dir_.string()), HasSubstr("a link out of the folder"));
  metadata("good.mcap, good.mcap");
  EXPECT_THAT(errorOf(dir_.string()), HasSubstr("twice"));
  // metadata.yaml itself a FIFO.
  fs::remove(path("metadata.yaml"));
  ASSERT_EQ(::mkfifo(path("metadata.yaml").c_str(), 0600), 0);
  EXPECT_THAT(errorOf(dir_.string()), HasSubstr("metadata.yaml: not a regular file"));
}

// A metadata.yaml nested 10,000 deep (issue 29), in block, flow and "- - -" form: one line
// naming the file, the line and what is wrong, not yaml-cpp's "bad file".
TEST_F(HostileBags, DeepYamlIsOneLineNamingTheFileAndTheNesting) {
  const int n = 10000;
  std::string block = "rosbag2_bagfile_information:\n";
  for (int i = 0; i < n; ++i)
    block += std::string(2 * (i + 1), ' ') + "k" + std::to_string(i) + ":\n";
  const std::string head = "rosbag2_bagfile_information:\n  version: 5\n  x: ";
  std::string dashes = "rosbag2_bagfile_information:\n  x:\n  ";
  for (int i = 0; i < n; ++i) dashes += "- ";
  dashes += "1\n";
  for (const std::string& text : {block, head + std::string(n, '[') + std::string(n, ']') + "\n",
                                  head + "'[[[[' " +
                                      [&] {
                                        std::string flow;
                                        for (int i = 0; i < n; ++i) flow += "{a: ";
                                        return flow + "1" + std::string(n, '}');
                                      }() +
                                      "\n",
                                  dashes}) {
    std::ofstream(path("metadata.yaml"), std::ios::trunc) << text;
    std::size_t frames = 0;
    const std::string error = framesOrError(dir_.string(), &frames);
    SCOPED_TRACE(text.substr(0, 80));
    EXPECT_THAT(error, HasSubstr("metadata.yaml: line "));
    EXPECT_THAT(error, HasSubstr(": nesting deeper than 256 levels"));
    EXPECT_EQ(error.find('\n'), std::string::npos);
    EXPECT_LT(error.size(), 300u);
  }
  // 200 levels are no error of nesting (the file is still no rosbag2 metadata).
  std::string ok = "rosbag2_bagfile_information:\n  version: 5\n  x: ";
  ok += std::string(200, '[') + std::string(200, ']') + "\n";
  std::ofstream(path("metadata.yaml"), std::ios::trunc) << ok;
  std::size_t frames = 0;
  EXPECT_THAT(framesOrError(dir_.string(), &frames), Not(HasSubstr("nesting")));
}

TEST_F(HostileBags, AJsonRecordingBeyondTheReadersBoundIsRefusedBeforeWriting) {
  // 1100 scans of 10,000 beams: 11 million beams, over 1 GiB as JSON; a few kB as MCAP.
  McapBuilder b;
  std::string records = scanChannel();
  for (int i = 0; i < 1100; ++i) {
    records += McapBuilder::message(kScanChannel, i, scan(i, 10000, 0.0005f, true));
  }
  b.chunk(zstdOf(records), records.size(), "zstd");
  const std::string file = path("long.mcap");
  McapBuilder::write(file, b.finish(""));
  const std::string out = path("long.json");
  const std::string problem = ::apfm::test::inLimitedChild([&]() -> std::string {
    const apfm::Run run = loadRun(file, LoadOptions{{}, true});
    try {
      writeResolvedRecording(out, run, Parameters{}, file);
      return "written";
    } catch (const Error& e) {
      const std::string what = e.what();
      if (what.find(".mcap") == std::string::npos || what.find(out) != 0) return what;
    }
    return fs::exists(out) ? "a file was left" : "";
  });
  EXPECT_EQ(problem, "");
}

}  // namespace
}  // namespace apfm::bag
