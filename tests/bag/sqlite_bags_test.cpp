#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "apfm/bag/bag_folder.h"
#include "apfm/bag/mcap_reader.h"
#include "apfm/bag/recording_file.h"
#include "apfm/bag/run_reader.h"
#include "apfm/bag/sqlite_bag_reader.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/run_resolver.h"
#include "cdr_builder.h"
#include "sqlite_bag_fixture.h"

namespace apfm::bag {
namespace {

namespace fs = std::filesystem;
using test::FixtureMessage;
using test::FixtureTopic;

constexpr std::int64_t kT0 = 1'700'000'000'000'000'000;

std::string tempDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("apfm_bag_sqlite_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

// Ten scans of four beams at 10 Hz, odometry at 20 Hz moving x = t.
std::vector<FixtureMessage> turtleMessages() {
  std::vector<FixtureMessage> m;
  for (int k = 0; k < 10; ++k) {
    const std::int64_t t = kT0 + k * 100'000'000;
    m.push_back({1, t + 1000,
                 test::laserScanCdr(false, false, 1'700'000'000,
                                    static_cast<std::uint32_t>(k * 100'000'000), -1.0f, 0.5f,
                                    {1.0f, 2.0f, 20.0f, 0.01f})});
  }
  for (int j = 0; j < 20; ++j) {
    const double t = 0.05 * j;
    m.push_back({2, kT0 + j * 50'000'000,
                 test::odometryCdr(false, false, 1'700'000'000,
                                   static_cast<std::uint32_t>(j * 50'000'000), t, 0, 0)});
  }
  m.push_back(
      {3, kT0, test::CdrBuilder(false, false).f64(1).f64(0).f64(0).f64(0).f64(0).f64(0).bytes()});
  return m;
}

const std::vector<FixtureTopic> kTopics = {{1, "/scan", "sensor_msgs/msg/LaserScan"},
                                           {2, "/odom", "nav_msgs/msg/Odometry"},
                                           {3, "/cmd_vel", "geometry_msgs/msg/Twist"}};

void expectTurtleRun(const Run& run) {
  ASSERT_EQ(run.frames.size(), 10u);
  const Frame& f = run.frames[3];
  ASSERT_TRUE(f.scan);
  EXPECT_NEAR(*f.time_s, 0.3, 1e-9);
  EXPECT_DOUBLE_EQ(f.scan->angle_min_rad, -1.0);
  EXPECT_DOUBLE_EQ(f.scan->increment_rad, 0.5);
  EXPECT_EQ(f.scan->range_max_m, 10.0);
  EXPECT_DOUBLE_EQ(f.scan->ranges_m[1], 2.0);
  EXPECT_TRUE(std::isnan(f.scan->ranges_m[2]));  // above range_max
  EXPECT_TRUE(std::isnan(f.scan->ranges_m[3]));  // below range_min
  ASSERT_TRUE(f.pose_world);
  EXPECT_NEAR(f.pose_world->x_m, 0.3, 1e-9);
  EXPECT_TRUE(f.repulsive.empty());  // solved by the caller
}

class SchemaVersions : public ::testing::TestWithParam<int> {};

TEST_P(SchemaVersions, EveryDbSchemaReads) {
  const std::string dir = tempDir("v" + std::to_string(GetParam()));
  const std::string db = dir + "/bag_0.db3";
  test::writeSqliteBag(db, GetParam(), kTopics, turtleMessages());
  SqliteBagReader reader(db, db, false);
  EXPECT_EQ(reader.schemaVersion(), GetParam());
  const BagInfo& info = reader.info();
  EXPECT_EQ(info.storage, "sqlite3");
  EXPECT_EQ(info.messages, 31u);
  ASSERT_EQ(info.topics.size(), 3u);
  EXPECT_EQ(info.topics[0].count, 10u);
  EXPECT_EQ(info.topics[1].count, 20u);
  EXPECT_EQ(info.start_time_ns, kT0);
  expectTurtleRun(loadRun(db));
}

INSTANTIATE_TEST_SUITE_P(Versions1To4, SchemaVersions, ::testing::Values(1, 2, 3, 4));

void writeMetadata(const std::string& dir, int version, const std::vector<std::string>& files,
                   const std::string& compression, const std::string& mode, bool qos_list) {
  std::ofstream y(dir + "/metadata.yaml");
  y << "rosbag2_bagfile_information:\n  version: " << version
    << "\n  storage_identifier: sqlite3\n  relative_file_paths:\n";
  for (const auto& f : files) y << "    - " << f << "\n";
  y << "  duration:\n    nanoseconds: 900000000\n  starting_time:\n"
       "    nanoseconds_since_epoch: "
    << kT0 << "\n  message_count: 31\n  topics_with_message_count:\n"
    << "    - topic_metadata:\n        name: /scan\n        type: sensor_msgs/msg/LaserScan\n"
       "        serialization_format: cdr\n";
  // Version 9 writes the QoS profiles as a YAML list; older versions as one string.
  if (qos_list) {
    y << "        offered_qos_profiles:\n          - history: keep_last\n            depth: 10\n";
  } else {
    y << "        offered_qos_profiles: \"- history: 3\\n  depth: 10\"\n";
  }
  y << "      message_count: 10\n  compression_format: \"" << compression
    << "\"\n  compression_mode: \"" << mode << "\"\n";
  if (version >= 6) y << "  custom_data: ~\n";
  if (version >= 8) y << "  ros_distro: jazzy\n";
}

class MetadataVersions : public ::testing::TestWithParam<int> {};

TEST_P(MetadataVersions, FolderWithTwoFilesPlaysAsOneTimeline) {
  const int v = GetParam();
  const std::string dir = tempDir("meta" + std::to_string(v));
  auto all = turtleMessages();
  std::vector<FixtureMessage> first, second;
  for (auto& m : all) (m.timestamp_ns < kT0 + 500'000'000 ? first : second).push_back(m);
  test::writeSqliteBag(dir + "/bag_0.db3", 3, kTopics, first);
  test::writeSqliteBag(dir + "/bag_1.db3", 3, kTopics, second);
  writeMetadata(dir, v, {"bag_0.db3", "bag_1.db3"}, "", "", v >= 9);
  BagFolder folder(dir);
  EXPECT_EQ(folder.metadataVersion(), v);
  EXPECT_EQ(folder.info().files.size(), 2u);
  EXPECT_EQ(folder.info().messages, 31u);
  EXPECT_EQ(folder.info().topics[0].count, 10u);
  expectTurtleRun(loadRun(dir));
  expectTurtleRun(loadRun(dir + "/metadata.yaml"));
}

INSTANTIATE_TEST_SUITE_P(Versions4To9, MetadataVersions, ::testing::Range(4, 10));

TEST(SqliteBags, ZstdMessageMode) {
  const std::string dir = tempDir("zstd_message");
  test::writeSqliteBag(dir + "/bag_0.db3", 4, kTopics, turtleMessages(), true);
  writeMetadata(dir, 5, {"bag_0.db3"}, "zstd", "MESSAGE", false);
  expectTurtleRun(loadRun(dir));
}

TEST(SqliteBags, ZstdFileMode) {
  const std::string dir = tempDir("zstd_file");
  test::writeSqliteBag(dir + "/plain.db3", 4, kTopics, turtleMessages());
  test::zstdFile(dir + "/plain.db3", dir + "/bag_0.db3.zstd");
  fs::remove(dir + "/plain.db3");
  writeMetadata(dir, 8, {"bag_0.db3.zstd"}, "zstd", "FILE", false);
  expectTurtleRun(loadRun(dir));
  // The compressed file alone is a bag too (told by its first bytes).
  expectTurtleRun(loadRun(dir + "/bag_0.db3.zstd"));
}

TEST(SqliteBags, MissingFileOfAFolderNamesIt) {
  const std::string dir = tempDir("missing");
  test::writeSqliteBag(dir + "/bag_0.db3", 3, kTopics, turtleMessages());
  writeMetadata(dir, 5, {"bag_0.db3", "bag_1.db3"}, "", "", false);
  try {
    loadRun(dir);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bag_1.db3, which is missing"), std::string::npos)
        << e.what();
  }
}

TEST(SqliteBags, DamagedMessageIsSkippedWithOneWarning) {
  const std::string dir = tempDir("short_cdr");
  auto messages = turtleMessages();
  messages[4].data.resize(30);  // scan 4 cut inside its ranges
  test::writeSqliteBag(dir + "/bag_0.db3", 4, kTopics, messages);
  const apfm::Run run = loadRun(dir + "/bag_0.db3");
  EXPECT_EQ(run.frames.size(), 9u);
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("/scan message 5"), std::string::npos) << run.warnings[0];
}

// The plotter's reading: scans kept as float32 in Run::scans, frame i's at i, in time order even
// where the storage holds them out of order, damage skipped as in the plain reading.
TEST(SqliteBags, CompactScansAreTheScansInTimeOrder) {
  const std::string dir = tempDir("compact");
  auto messages = turtleMessages();
  std::reverse(messages.begin(), messages.begin() + 10);  // scans stored last first
  messages[6].data.resize(30);                            // scan 3 (stored 7th) cut short
  test::writeSqliteBag(dir + "/bag_0.db3", 4, kTopics, messages);
  LoadOptions options;
  options.compact_scans = true;
  apfm::Run run = loadRun(dir + "/bag_0.db3", options);
  ASSERT_EQ(run.frames.size(), 9u);
  ASSERT_EQ(run.scans.size(), 9u);
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("/scan message 7"), std::string::npos) << run.warnings[0];
  const apfm::Run plain = loadRun(dir + "/bag_0.db3");
  ASSERT_EQ(plain.frames.size(), 9u);
  Frame scratch;
  for (std::size_t k = 0; k < 9; ++k) {
    EXPECT_FALSE(run.frames[k].scan);
    const Frame& f = run.frameAt(k, scratch);
    EXPECT_EQ(f.time_s, plain.frames[k].time_s) << k;
    const double want_t = 0.1 * static_cast<double>(k < 3 ? k : k + 1);
    EXPECT_NEAR(*f.time_s, want_t, 1e-9) << k;
    ASSERT_TRUE(f.scan);
    EXPECT_EQ(f.scan->angle_min_rad, -1.0);
    EXPECT_EQ(f.scan->increment_rad, 0.5);
    EXPECT_EQ(f.scan->range_max_m, 10.0);
    ASSERT_EQ(f.scan->size(), 4u);
    EXPECT_EQ(f.scan->ranges_m[0], 1.0);
    EXPECT_EQ(f.scan->ranges_m[1], 2.0);
    EXPECT_TRUE(std::isnan(f.scan->ranges_m[2]));  // above range_max
    EXPECT_TRUE(std::isnan(f.scan->ranges_m[3]));  // below range_min
    EXPECT_EQ(f.pose_world->x_m, plain.frames[k].pose_world->x_m);
  }
}

TEST(SqliteBags, TruncatedDatabaseLoadsWhatIsIntactOrSaysWhy) {
  const std::string dir = tempDir("truncated");
  std::vector<FixtureMessage> many;
  for (int k = 0; k < 400; ++k) {
    many.push_back(
        {1, kT0 + std::int64_t{k} * 100'000'000,
         test::laserScanCdr(false, false, 0, 0, -1.0f, 0.01f, std::vector<float>(200, 1.5f))});
  }
  test::writeSqliteBag(dir + "/bag_0.db3", 4, kTopics, many);
  const auto size = fs::file_size(dir + "/bag_0.db3");
  fs::resize_file(dir + "/bag_0.db3", size / 2);
  try {
    const apfm::Run run = loadRun(dir + "/bag_0.db3");
    EXPECT_GT(run.frames.size(), 0u);
    EXPECT_LT(run.frames.size(), 400u);
    ASSERT_EQ(run.warnings.size(), 1u);
    EXPECT_NE(run.warnings[0].find("message "), std::string::npos) << run.warnings[0];
    // Said as such (from the header's page count), not only as sqlite's "malformed".
    EXPECT_NE(run.warnings[0].find("truncated"), std::string::npos) << run.warnings[0];
  } catch (const Error& e) {
    // sqlite may refuse the cut file at once; the message then names it.
    EXPECT_NE(std::string(e.what()).find("bag_0.db3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

// `apfm resolve BAG` keeps the bag's clock: frame times still count from the first scan (the
// recording format's `time`), the JSON recording says where that was (`meta.start_time_ns`) and
// the MCAP recording is stamped on the bag's own clock; both read back to the same run.
TEST(SqliteBags, ResolvedBagKeepsItsStamps) {
  const std::string dir = tempDir("stamps");
  test::writeSqliteBag(dir + "/bag_0.db3", 4, kTopics, turtleMessages());
  const apfm::Run bag = loadRun(dir + "/bag_0.db3");
  ASSERT_EQ(bag.start_time_ns, kT0);  // the first scan's header stamp, not its log time
  const apfm::Run solved = resolveRun(bag, Parameters{}, "bag");
  EXPECT_EQ(solved.start_time_ns, kT0);

  writeRecording(dir + "/run.json", solved);
  const apfm::Run json = readForcesFile(dir + "/run.json");
  EXPECT_EQ(json.start_time_ns, kT0);
  ASSERT_EQ(json.frames.size(), 10u);
  EXPECT_EQ(*json.frames[0].time_s, 0.0);
  EXPECT_NEAR(*json.frames[3].time_s, 0.3, 1e-9);
  // Read as an exact integer: a double would round 1.7e18 to a multiple of 256.
  std::ifstream in(dir + "/run.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"start_time_ns\":1700000000000000000"), std::string::npos);

  writeRecording(dir + "/run.mcap", solved);
  McapReader mcap(dir + "/run.mcap");
  EXPECT_EQ(mcap.info().start_time_ns, kT0);
  EXPECT_NEAR(mcap.info().durationS(), 0.9, 1e-9);
  const apfm::Run back = loadRun(dir + "/run.mcap");
  ASSERT_TRUE(back.meta);  // our recording, not a bag to solve again
  EXPECT_EQ(back.start_time_ns, kT0);
  ASSERT_EQ(back.frames.size(), 10u);
  EXPECT_EQ(*back.frames[0].time_s, 0.0);
  EXPECT_NEAR(*back.frames[9].time_s, 0.9, 1e-9);

  // A run re-solved from that recording keeps the clock again.
  const apfm::Run again = resolveRun(back, Parameters{}, "run.mcap");
  writeRecording(dir + "/again.mcap", again);
  EXPECT_EQ(McapReader(dir + "/again.mcap").info().start_time_ns, kT0);

  // Simulated runs have no clock: nothing is added to their meta.
  apfm::Run simulated = solved;
  simulated.start_time_ns.reset();
  writeRecording(dir + "/sim.json", simulated);
  std::ifstream sim(dir + "/sim.json");
  const std::string sim_text((std::istreambuf_iterator<char>(sim)),
                             std::istreambuf_iterator<char>());
  EXPECT_EQ(sim_text.find("start_time_ns"), std::string::npos);
}

// A bag records no safe direction: `apfm resolve` compares each frame with its scan solved as
// the plotter shows it (`shown`, the base parameters). The same parameters change nothing,
// other ones change the frames whose direction moves; without `shown` every solved frame
// counts as changed (it gained a direction). MCAP (solved in chunks) and JSON agree.
TEST(SqliteBags, ResolvedBagIsComparedWithTheDirectionsShown) {
  const std::string dir = tempDir("shown");
  test::writeSqliteBag(dir + "/bag_0.db3", 4, kTopics, turtleMessages());
  LoadOptions compact;
  compact.compact_scans = true;
  const apfm::Run bag = loadRun(dir + "/bag_0.db3", compact);
  const Parameters shown;
  Parameters other;
  other.goal_deg = 20.0;  // the fixture's scans are alike: every frame turns, or none does
  const auto expected =
      changedSafeDirections(resolveRun(bag, shown, "bag"), resolveRun(bag, other, "bag"));
  ASSERT_FALSE(expected.empty());
  for (const std::string& out : {dir + "/run.mcap", dir + "/run.json"}) {
    EXPECT_TRUE(
        writeResolvedRecording(out, bag, shown, "bag", &shown).changed_safe_direction.empty())
        << out;
    EXPECT_EQ(writeResolvedRecording(out, bag, other, "bag", &shown).changed_safe_direction,
              expected)
        << out;
    EXPECT_EQ(writeResolvedRecording(out, bag, shown, "bag").changed_safe_direction.size(),
              bag.frames.size())
        << out;
  }
}

TEST(SqliteBags, BadStartTimeIsNamed) {
  const std::string dir = tempDir("bad_start");
  std::ofstream(dir + "/run.json")
      << R"({"forces": [], "meta": {"format": "apfm-recording", "version": 1, "start_time_ns": 1.5}})";
  try {
    readForcesFile(dir + "/run.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("meta.start_time_ns: expected a whole number"),
              std::string::npos)
        << e.what();
  }
}

TEST(SqliteBags, NoLaserScanTopicIsOneLine) {
  const std::string dir = tempDir("no_scan");
  test::writeSqliteBag(dir + "/bag_0.db3", 2, {{2, "/odom", "nav_msgs/msg/Odometry"}}, {});
  try {
    loadRun(dir + "/bag_0.db3");
    FAIL();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bag_0.db3: no sensor_msgs/msg/LaserScan topic"), std::string::npos)
        << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}

}  // namespace
}  // namespace apfm::bag
