// Reads the bags tests/npm/write_test_bags.js writes with the reference MCAP and CDR packages
// (the ctest fixture bag_npm_bags runs it into APFM_NPM_BAGS_DIR before these tests).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <tuple>

#include "apfm/bag/mcap_reader.h"
#include "apfm/bag/mcap_recording.h"
#include "apfm/bag/run_reader.h"
#include "apfm/error.h"

namespace apfm::bag {
namespace {

namespace fs = std::filesystem;

std::string bagPath(const std::string& name) {
  const std::string p = std::string(APFM_NPM_BAGS_DIR) + "/" + name;
  // Missing means the node fixture did not run or failed: that is a failure, never a skip.
  if (!fs::exists(p)) ADD_FAILURE() << p << " missing: run `npm ci` in tests/npm";
  return p;
}

constexpr double kInc270 = 270.0 * std::numbers::pi / 180.0 / 1080.0;

void expectLidar270Run(const Run& run) {
  ASSERT_EQ(run.frames.size(), 20u);
  EXPECT_TRUE(run.warnings.empty()) << run.warnings.front();
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    const Frame& f = run.frames[k];
    ASSERT_TRUE(f.scan);
    EXPECT_NEAR(*f.time_s, 0.1 * static_cast<double>(k), 1e-9);
    ASSERT_EQ(f.scan->size(), 1081u);
    EXPECT_NEAR(f.scan->angle_min_rad, -0.75 * std::numbers::pi, 1e-6);
    EXPECT_NEAR(f.scan->increment_rad, kInc270, 1e-7);
    EXPECT_EQ(f.scan->range_max_m, 10.0);
    EXPECT_DOUBLE_EQ(f.scan->ranges_m[0], 4.0);
    for (std::size_t i : {3, 4, 5, 6}) EXPECT_TRUE(std::isnan(f.scan->ranges_m[i])) << i;
    EXPECT_NEAR(f.scan->ranges_m[540], 2.0 + 0.01 * static_cast<double>(k), 1e-6);
    // Odometry moves x = 0.1 t, y = -0.05 t, yaw = 0.2 t from 5 ms on: interpolated exactly.
    const double t = 0.1 * static_cast<double>(k);
    if (k == 0) {
      EXPECT_FALSE(f.pose_world);  // the first scan is before the first odometry
      continue;
    }
    ASSERT_TRUE(f.pose_world) << k;
    EXPECT_NEAR(f.pose_world->x_m, 0.1 * t, 1e-9);
    EXPECT_NEAR(f.pose_world->y_m, -0.05 * t, 1e-9);
    EXPECT_NEAR(f.pose_world->yaw_rad, 0.2 * t, 1e-9);
  }
}

/// Loads `path` both ways and expects the compact run to expand to the plain one exactly: the
/// same readings (no return where it has one), geometry, times, poses and warnings.
void expectCompactExpandsToPlain(const std::string& path) {
  const apfm::Run plain = loadRun(path);
  LoadOptions options;
  options.compact_scans = true;
  const apfm::Run compact = loadRun(path, options);
  ASSERT_EQ(compact.frames.size(), plain.frames.size());
  ASSERT_EQ(compact.scans.size(), plain.frames.size());
  EXPECT_TRUE(plain.scans.empty());
  EXPECT_EQ(compact.warnings, plain.warnings);
  EXPECT_EQ(compact.start_time_ns, plain.start_time_ns);
  Frame scratch;
  for (std::size_t k = 0; k < plain.frames.size(); ++k) {
    EXPECT_FALSE(compact.frames[k].scan) << k;  // held in the store, not as doubles
    const Frame& c = compact.frameAt(k, scratch);
    const Frame& p = plain.frames[k];
    ASSERT_TRUE(c.scan && p.scan) << k;
    EXPECT_EQ(c.scan->angle_min_rad, p.scan->angle_min_rad);
    EXPECT_EQ(c.scan->increment_rad, p.scan->increment_rad);
    EXPECT_EQ(c.scan->range_max_m, p.scan->range_max_m);
    ASSERT_EQ(c.scan->size(), p.scan->size());
    for (std::size_t i = 0; i < p.scan->size(); ++i) {
      const double a = c.scan->ranges_m[i], b = p.scan->ranges_m[i];
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << k << " beam " << i;
    }
    EXPECT_EQ(c.time_s, p.time_s);
    EXPECT_EQ(c.pose_world.has_value(), p.pose_world.has_value());
    if (c.pose_world && p.pose_world) {
      EXPECT_EQ(c.pose_world->x_m, p.pose_world->x_m);
      EXPECT_EQ(c.pose_world->yaw_rad, p.pose_world->yaw_rad);
    }
  }
}

TEST(NpmBags, CompactScansExpandToTheSameRun) {
  for (const char* name :
       {"scans_zstd.mcap", "scans_lz4.mcap", "scans_small_chunks.mcap", "scans_unindexed.mcap",
        "scans_360_unchunked.mcap", "scans_no_odometry.mcap"}) {
    SCOPED_TRACE(name);
    expectCompactExpandsToPlain(bagPath(name));
  }
  // The 270 deg 1081-beam scans, no returns included, as the plain reader gives them.
  LoadOptions options;
  options.compact_scans = true;
  apfm::Run compact = loadRun(bagPath("scans_zstd.mcap"), options);
  compact.expandScans();
  expectLidar270Run(compact);
}

TEST(NpmBags, ZstdChunks) { expectLidar270Run(loadRun(bagPath("scans_zstd.mcap"))); }
TEST(NpmBags, Lz4Chunks) { expectLidar270Run(loadRun(bagPath("scans_lz4.mcap"))); }
TEST(NpmBags, SmallChunks) { expectLidar270Run(loadRun(bagPath("scans_small_chunks.mcap"))); }

TEST(NpmBags, IndexedFileIsReadThroughItsSummary) {
  McapReader mcap(bagPath("scans_zstd.mcap"));
  EXPECT_TRUE(mcap.indexed());
  EXPECT_EQ(mcap.profile(), "ros2");
  EXPECT_EQ(mcap.info().messages, 80u);
  EXPECT_EQ(mcap.info().topics.at(0).count, 20u);
  EXPECT_EQ(mcap.info().topics.at(1).count, 60u);
}

TEST(NpmBags, UnindexedFileIsReadByALinearScan) {
  McapReader mcap(bagPath("scans_unindexed.mcap"));
  EXPECT_FALSE(mcap.indexed());
  EXPECT_EQ(mcap.info().messages, 80u);
  EXPECT_TRUE(mcap.damage().empty());
  expectLidar270Run(loadRun(bagPath("scans_unindexed.mcap")));
}

TEST(NpmBags, FullCircleFloat32ScansWithoutChunks) {
  const apfm::Run run = loadRun(bagPath("scans_360_unchunked.mcap"));
  ASSERT_EQ(run.frames.size(), 30u);
  const Frame& f = *std::find_if(run.frames.begin(), run.frames.end(),
                                 [](const Frame& x) { return x.scan && x.time_s > 0.95; });
  EXPECT_EQ(f.scan->size(), 360u);
  // 360 float32 increments of 2 pi / 360 fall short of the circle by ~1e-5 deg: still full.
  EXPECT_TRUE(f.scan->coversFullCircle());
  // Scan 0 has a zero stamp: its log time (2 ms after its nominal time) stands in, and times
  // count from it.
  EXPECT_NEAR(*run.frames.back().time_s, 2.898, 1e-9);
}

// Regression: a summary with statistics but no chunk indexes (messages outside chunks) sends the
// reader to a linear scan, which must count every message once, not on top of the statistics.
TEST(NpmBags, SummaryWithoutChunksCountsEachMessageOnce) {
  const std::string path = bagPath("scans_360_unchunked.mcap");
  const auto info = inspectBag(path);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->messages, 120u);  // 30 scans over 3 s and odometry at 30 Hz from 5 ms: 90
  ASSERT_EQ(info->topics.size(), 2u);
  EXPECT_EQ(info->topics[0].name, "/scan");
  EXPECT_EQ(info->topics[0].count, 30u);
  EXPECT_EQ(info->topics[1].name, "/odom");
  EXPECT_EQ(info->topics[1].count, 90u);
  McapReader mcap(path);
  EXPECT_EQ(mcap.info().messages, 120u);
  EXPECT_TRUE(mcap.damage().empty()) << mcap.damage().front();
}

TEST(NpmBags, NoOdometryMeansNoPoses) {
  const apfm::Run run = loadRun(bagPath("scans_no_odometry.mcap"));
  ASSERT_EQ(run.frames.size(), 10u);
  for (const Frame& f : run.frames) EXPECT_FALSE(f.pose_world);
}

TEST(NpmBags, SeveralScanTopicsNeedAChoice) {
  const std::string path = bagPath("two_scan_topics.mcap");
  try {
    loadRun(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ": several sensor_msgs/msg/LaserScan topics (/scan_front, /scan_rear); "
                  "choose one with --scan-topic");
  }
  LoadOptions choose;
  choose.topics.scan_topic = "/scan_rear";
  EXPECT_EQ(loadRun(path, choose).frames.size(), 5u);
  choose.topics.scan_topic = "/nope";
  EXPECT_THROW(loadRun(path, choose), Error);
  choose.topics = {"/scan_front", "/scan_rear"};  // an odometry topic that is a LaserScan
  EXPECT_THROW(loadRun(path, choose), Error);
  // /scan among several is the default.
  EXPECT_EQ(loadRun(bagPath("scan_and_scan2.mcap")).frames.size(), 5u);
}

TEST(NpmBags, OurRecordingLoadsAsTheRecordingItIs) {
  const std::string path = bagPath("recording.mcap");
  EXPECT_FALSE(inspectBag(path));  // not a foreign bag
  const apfm::Run run = loadRun(path);
  ASSERT_TRUE(run.meta);
  EXPECT_EQ(run.meta->status, "reached");
  ASSERT_EQ(run.frames.size(), 5u);
  const Frame& f = run.frames[2];
  EXPECT_NEAR(*f.time_s, 1.0, 1e-9);
  ASSERT_EQ(f.total.size(), 8u);
  EXPECT_DOUBLE_EQ(f.total[0].magnitude, 3.0);
  EXPECT_NEAR(f.total[0].angle_deg, -135.0, 1e-9);
  EXPECT_NEAR(*f.safe_angle_deg, -45.0, 1e-9);
  ASSERT_TRUE(f.obstacles);
  EXPECT_EQ(f.obstacles->at(0).first_beam, 4u);
  ASSERT_TRUE(f.scan);
  EXPECT_TRUE(std::isnan(f.scan->ranges_m[1]));  // +inf: no return
  ASSERT_TRUE(f.pose_world);
  EXPECT_DOUBLE_EQ(f.pose_world->y_m, 4.0);
  EXPECT_NEAR(f.pose_world->yaw_rad, 0.5, 1e-12);
  // A recording's scans are doubles in its frames whatever the caller asks.
  LoadOptions compact;
  compact.compact_scans = true;
  const apfm::Run same = loadRun(path, compact);
  EXPECT_TRUE(same.scans.empty());
  ASSERT_TRUE(same.frames[2].scan);
  EXPECT_EQ(same.frames[2].scan->size(), f.scan->size());
}

// Damage: the zstd bag's bytes with one thing broken at a time.
std::vector<char> bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
std::string writeBytes(const std::string& name, const std::vector<char>& bytes) {
  const std::string p = ::testing::TempDir() + "/apfm_npm_" + name;
  std::ofstream(p, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

// Walks the records from the magic to chunk `n` (from 1) and flips a byte of its compressed
// data; false when the file has fewer chunks.
bool damageChunk(std::vector<char>& bytes, std::size_t n) {
  std::size_t pos = 8, chunks = 0;
  while (pos + 9 <= bytes.size()) {
    std::uint64_t len = 0;
    for (int i = 7; i >= 0; --i) len = (len << 8) | static_cast<unsigned char>(bytes[pos + 1 + i]);
    if (bytes[pos] == 0x06 && ++chunks == n) {
      bytes[pos + 9 + len - 4] = static_cast<char>(bytes[pos + 9 + len - 4] ^ 0x5A);
      return true;
    }
    pos += 9 + len;
  }
  return false;
}

TEST(NpmBagsDamage, TruncatedFileLoadsItsIntactChunksWithOneWarning) {
  auto bytes = bytesOf(bagPath("scans_small_chunks.mcap"));
  bytes.resize(bytes.size() / 2);
  const std::string path = writeBytes("truncated.mcap", bytes);
  expectCompactExpandsToPlain(path);
  const apfm::Run run = loadRun(path);
  EXPECT_GT(run.frames.size(), 3u);
  EXPECT_LT(run.frames.size(), 20u);
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("byte "), std::string::npos) << run.warnings[0];
  EXPECT_NE(run.warnings[0].find("truncated"), std::string::npos) << run.warnings[0];
}

TEST(NpmBagsDamage, ChunkWithABadCrcIsSkipped) {
  auto bytes = bytesOf(bagPath("scans_small_chunks.mcap"));
  ASSERT_TRUE(damageChunk(bytes, 5));
  const std::string path = writeBytes("bad_chunk.mcap", bytes);
  expectCompactExpandsToPlain(path);
  const apfm::Run run = loadRun(path);
  EXPECT_GT(run.frames.size(), 10u);
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("byte "), std::string::npos) << run.warnings[0];
}

// One message as a test compares it: topic, log time, number across the file, bytes.
using Seen = std::tuple<std::size_t, std::int64_t, std::uint64_t, std::string>;

Seen seen(const BagMessage& m, std::uint64_t before) {
  return {m.topic, m.log_time_ns, before + m.number,
          std::string(reinterpret_cast<const char*>(m.data.data()), m.data.size())};
}

// A bag of many small chunks read in parts at once is the bag read whole: the same messages
// in the same order once the parts are joined and numbered across, the same damage.
void expectPartsAreTheWhole(const std::string& path, bool damaged) {
  McapReader whole(path);
  const std::vector<bool> all(whole.info().topics.size(), true);
  std::vector<Seen> want;
  whole.readMessages(
      all, [&](const BagMessage& m) { want.push_back(seen(m, 0)); }, nullptr, nullptr);
  ASSERT_GT(want.size(), 20u);
  EXPECT_EQ(whole.damage().empty(), !damaged);
  for (const std::size_t parts : {2, 3, 8}) {
    McapReader split(path);
    std::vector<std::vector<Seen>> got(parts);
    double last_progress = -1.0;
    const std::vector<std::uint64_t> counts = split.readMessagesInParts(
        all, [&](std::size_t p, const BagMessage& m) { got.at(p).push_back(seen(m, 0)); }, parts,
        [&](double f) { last_progress = f; }, nullptr);
    ASSERT_GE(counts.size(), 2u) << "read as one part";
    ASSERT_LE(counts.size(), parts);
    std::vector<Seen> joined;
    std::uint64_t before = 0;
    for (std::size_t p = 0; p < counts.size(); ++p) {
      for (Seen s : got[p]) {
        std::get<2>(s) += before;
        joined.push_back(s);
      }
      before += counts[p];
    }
    EXPECT_EQ(joined, want) << parts << " parts";
    EXPECT_EQ(split.damage(), whole.damage()) << parts << " parts";
    EXPECT_EQ(last_progress, 1.0);
  }
}

TEST(NpmBags, PartsReadAtOnceAreTheWholeRead) {
  expectPartsAreTheWhole(bagPath("scans_small_chunks.mcap"), false);
}

TEST(NpmBagsDamage, PartsReadAtOnceSkipTheDamageTheWholeReadSkips) {
  auto bytes = bytesOf(bagPath("scans_small_chunks.mcap"));
  ASSERT_TRUE(damageChunk(bytes, 9));
  expectPartsAreTheWhole(writeBytes("bad_late_chunk.mcap", bytes), true);
}

TEST(NpmBagsDamage, EmptyAndForeignFilesAreOneLine) {
  const std::string empty = writeBytes("empty.mcap", {});
  try {
    loadRun(empty);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(empty), std::string::npos);
  }
  auto bytes = bytesOf(bagPath("scans_zstd.mcap"));
  bytes.resize(12);  // the magic and a scrap of the header
  EXPECT_THROW(loadRun(writeBytes("stub.mcap", bytes)), Error);
}

}  // namespace
}  // namespace apfm::bag
