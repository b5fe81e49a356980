#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "apfm/bag/cdr_reader.h"
#include "apfm/bag/mcap_writer.h"
#include "apfm/bag/recording_schemas.h"
#include "apfm/bag/ros_messages.h"
#include "apfm/bag/run_reader.h"
#include "apfm/run.h"
#include "cdr_builder.h"

namespace apfm::bag {
namespace {

using test::CdrBuilder;

struct Encoding {
  bool big_endian;
  bool xcdr2;
};

class CdrEncodings : public ::testing::TestWithParam<Encoding> {};

TEST_P(CdrEncodings, LaserScanDecodes) {
  const auto [big, x2] = GetParam();
  const auto data = test::laserScanCdr(big, x2, 12, 345, -1.5f, 0.25f, {1.0f, 2.5f, INFINITY});
  const LaserScanMessage m = decodeLaserScan(data);
  EXPECT_EQ(m.stamp.sec, 12);
  EXPECT_EQ(m.stamp.nanosec, 345u);
  EXPECT_EQ(m.frame_id, "base_scan");
  EXPECT_FLOAT_EQ(m.angle_min_rad, -1.5f);
  EXPECT_FLOAT_EQ(m.angle_increment_rad, 0.25f);
  EXPECT_FLOAT_EQ(m.range_max_m, 10.0f);
  ASSERT_EQ(m.ranges_m.size(), 3u);
  EXPECT_FLOAT_EQ(m.ranges_m[1], 2.5f);
  EXPECT_TRUE(std::isinf(m.ranges_m[2]));
}

TEST_P(CdrEncodings, OdometryDecodesWhereEightByteFieldsAlignDifferently) {
  const auto [big, x2] = GetParam();
  // The child frame "base_link" ends at offset 34: the first float64 goes to 36 in XCDR2 and to
  // 40 in XCDR1, so a reader with the wrong rule reads garbage.
  const auto data = test::odometryCdr(big, x2, 1, 2, 3.25, -1.5, 0.75);
  const OdometryMessage m = decodeOdometry(data);
  EXPECT_EQ(m.child_frame_id, "base_link");
  EXPECT_DOUBLE_EQ(m.position_m.x, 3.25);
  EXPECT_DOUBLE_EQ(m.position_m.y, -1.5);
  EXPECT_NEAR(m.orientation.yawRad(), 0.75, 1e-12);
  EXPECT_DOUBLE_EQ(m.angular_radps.z, 0.2);
}

TEST_P(CdrEncodings, TwistAndTfDecode) {
  const auto [big, x2] = GetParam();
  CdrBuilder twist(big, x2);
  twist.f64(1).f64(2).f64(3).f64(4).f64(5).f64(6);
  const TwistMessage t = decodeTwist(twist.bytes());
  EXPECT_DOUBLE_EQ(t.linear_mps.y, 2);
  EXPECT_DOUBLE_EQ(t.angular_radps.z, 6);

  CdrBuilder tf(big, x2);
  tf.u32(2);
  for (int i = 0; i < 2; ++i) {
    tf.header(7, 8, "odom").str(i ? "base_scan" : "base_link");
    tf.f64(i).f64(2 * i).f64(0).f64(0).f64(0).f64(0).f64(1);
  }
  const TfMessage m = decodeTfMessage(tf.bytes());
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[1].child_frame_id, "base_scan");
  EXPECT_DOUBLE_EQ(m[1].translation_m.y, 2);
  EXPECT_DOUBLE_EQ(m[1].rotation.w, 1);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, CdrEncodings,
                         ::testing::Values(Encoding{false, false}, Encoding{true, false},
                                           Encoding{false, true}, Encoding{true, true}));

// A covariance skipped at once lands where 36 reads of f64 would: aligned to 8 in XCDR1, to 4 in
// XCDR2, whatever came before; a short one is Short.
TEST_P(CdrEncodings, SkippedFloat64ArrayEndsWhereItsReadsWould) {
  const Encoding e = GetParam();
  for (const int lead : {0, 1, 2, 3}) {
    CdrBuilder b(e.big_endian, e.xcdr2);
    for (int i = 0; i < lead; ++i) b.u32(7);
    for (int i = 0; i < 5; ++i) b.f64(0.25 * i);
    b.u32(0xC0FFEE);
    CdrReader skipped(b.bytes());
    CdrReader read(b.bytes());
    for (int i = 0; i < lead; ++i) {
      (void)skipped.u32();
      (void)read.u32();
    }
    skipped.skipF64s(5);
    for (int i = 0; i < 5; ++i) (void)read.f64();
    EXPECT_EQ(skipped.offset(), read.offset()) << lead;
    EXPECT_EQ(skipped.u32(), 0xC0FFEEu);
    CdrReader whole(b.bytes());
    for (int i = 0; i < lead; ++i) (void)whole.u32();
    EXPECT_THROW(whole.skipF64s(6), CdrReader::Short);
  }
}

TEST(Cdr, EveryShortenedLaserScanIsAnErrorNotACrash) {
  const auto data = test::laserScanCdr(false, false, 1, 0, 0, 0.1f, {1, 2, 3, 4});
  for (std::size_t n = 0; n < data.size(); ++n) {
    std::span<const std::byte> cut(data.data(), n);
    // The last field is the intensities' count: every shorter buffer lacks something.
    EXPECT_THROW(decodeLaserScan(cut), CdrError) << n << " bytes";
  }
  EXPECT_NO_THROW(decodeLaserScan(data));
}

// A bag read in parts at once (loadRun reads one part a core) numbers an undecodable message
// across the whole file, as a bag read whole does: here the 31st of 40, in a late chunk.
TEST(Cdr, AMessageThatDoesNotDecodeIsNamedByItsNumberInTheFile) {
  const std::string path = ::testing::TempDir() + "/apfm_short_scan.mcap";
  {
    McapWriter::Options options;
    options.chunk_bytes = 300;  // two scans a chunk: twenty chunks
    McapWriter w(path, options);
    const auto channel = w.addChannel(
        "/scan", "cdr", w.addSchema(kLaserScanSchemaName, "ros2msg", kLaserScanDefinition));
    for (int i = 1; i <= 40; ++i) {
      std::vector<std::byte> cdr =
          test::laserScanCdr(false, false, 100 + i, 0, -1.5f, 0.1f, std::vector<float>(30, 1.0f));
      if (i == 31) cdr.erase(cdr.end() - 60, cdr.end());  // its ranges cut short
      const auto t = static_cast<std::uint64_t>(100 + i) * 1'000'000'000ULL;
      w.addMessage(channel, t, t,
                   std::string_view(reinterpret_cast<const char*>(cdr.data()), cdr.size()));
    }
    w.close();
  }
  const apfm::Run run = loadRun(path);
  EXPECT_EQ(run.frames.size(), 39u);
  ASSERT_EQ(run.warnings.size(), 1u);
  EXPECT_NE(run.warnings[0].find("/scan message 31:"), std::string::npos) << run.warnings[0];
}

TEST(Cdr, HugeSequenceLengthIsRefusedBeforeAnyAllocation) {
  CdrBuilder b(false, false);
  b.header(0, 0, "x").f32(0).f32(0).f32(0.1f).f32(0).f32(0).f32(0).f32(10);
  b.u32(0xFFFFFFF0u);  // ranges: four billion floats in a 60-byte message
  try {
    decodeLaserScan(b.bytes());
    FAIL() << "no error";
  } catch (const CdrError& e) {
    EXPECT_NE(e.what.find("shorter"), std::string::npos) << e.what;
  }
}

TEST(Cdr, UnknownEncapsulationIsAnError) {
  std::vector<std::byte> pl = {std::byte{0}, std::byte{3}, std::byte{0}, std::byte{0},
                               std::byte{0}, std::byte{0}, std::byte{0}, std::byte{0}};
  EXPECT_THROW(decodeTwist(pl), CdrError);
}

TEST(Cdr, AlignmentCountsFromTheEndOfTheHeader) {
  // A uint8 then a uint32: three padding bytes after the header's offset 0, not the buffer's.
  std::vector<std::byte> d = {std::byte{0},  std::byte{1}, std::byte{0}, std::byte{0},
                              std::byte{9},  std::byte{0}, std::byte{0}, std::byte{0},
                              std::byte{42}, std::byte{0}, std::byte{0}, std::byte{0}};
  CdrReader r(d);
  EXPECT_EQ(r.u8(), 9);
  EXPECT_EQ(r.u32(), 42u);
  EXPECT_THROW(r.u8(), CdrReader::Short);
}

}  // namespace
}  // namespace apfm::bag
