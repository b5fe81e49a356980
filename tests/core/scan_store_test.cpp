#include "apfm/scan_store.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "apfm/run.h"

namespace apfm {
namespace {

constexpr float kNoReturn = std::numeric_limits<float>::quiet_NaN();

/// A 270 deg sensor's sweep of 1081 float32 beams (a Hokuyo's), every third a no return, the
/// others odd values a float holds exactly and the smallest and largest floats.
std::vector<float> hokuyoRanges(float shift) {
  std::vector<float> r(1081);
  for (std::size_t i = 0; i < r.size(); ++i) {
    r[i] = i % 3 == 0 ? kNoReturn : 0.1f * static_cast<float>(i) + shift;
  }
  r[1] = std::numeric_limits<float>::denorm_min();
  r[2] = std::numeric_limits<float>::max();
  return r;
}

const float kInc270 = static_cast<float>(270.0 * std::numbers::pi / 180.0 / 1080.0);
const float kMin270 = static_cast<float>(-0.75 * std::numbers::pi);

void expectSameReadings(const Scan& scan, const std::vector<float>& want) {
  ASSERT_EQ(scan.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (std::isnan(want[i])) {
      EXPECT_TRUE(std::isnan(scan.ranges_m[i])) << i;
    } else {
      // Widening a float to double is exact: equal, not near.
      EXPECT_EQ(scan.ranges_m[i], static_cast<double>(want[i])) << i;
      EXPECT_EQ(static_cast<float>(scan.ranges_m[i]), want[i]) << i;
    }
  }
}

TEST(ScanStore, Float32ReadingsComeBackExactly) {
  ScanStore store;
  const std::vector<float> a = hokuyoRanges(0.0f), b = hokuyoRanges(0.5f);
  store.append(kMin270, kInc270, 10.0, a);
  store.append(kMin270, kInc270, std::nullopt, b);
  ASSERT_EQ(store.size(), 2u);
  const Scan s0 = store.scan(0);
  expectSameReadings(s0, a);
  EXPECT_EQ(s0.angle_min_rad, static_cast<double>(kMin270));
  EXPECT_EQ(s0.increment_rad, static_cast<double>(kInc270));
  EXPECT_EQ(s0.range_max_m, 10.0);
  EXPECT_NEAR(s0.angleRad(1080), 0.75 * std::numbers::pi, 1e-6);
  EXPECT_FALSE(s0.coversFullCircle());
  const Scan s1 = store.scan(1);
  expectSameReadings(s1, b);
  EXPECT_FALSE(s1.range_max_m);
}

TEST(ScanStore, ScanIntoReplacesWhateverTheScanHeld) {
  ScanStore store;
  const std::vector<float> small = {1.0f, kNoReturn};
  store.append(0.0, 0.5, 4.0, small);
  store.append(-1.0, -0.25, std::nullopt, {});
  Scan out;
  out.ranges_m.assign(50, 9.0);
  out.range_max_m = 1.0;
  store.scanInto(0, out);
  expectSameReadings(out, small);
  EXPECT_EQ(out.range_max_m, 4.0);
  store.scanInto(1, out);
  EXPECT_EQ(out.size(), 0u);
  EXPECT_EQ(out.angle_min_rad, -1.0);
  EXPECT_EQ(out.increment_rad, -0.25);
  EXPECT_FALSE(out.range_max_m);
}

TEST(ScanStore, ReorderMovesScansNotReadings) {
  ScanStore store;
  for (int k = 0; k < 4; ++k) {
    const std::vector<float> r(static_cast<std::size_t>(k + 1), static_cast<float>(k));
    store.append(static_cast<double>(k), 1.0, std::nullopt, r);
  }
  store.reorder({2, 0, 3, 1});
  const std::vector<int> want = {2, 0, 3, 1};
  for (std::size_t i = 0; i < want.size(); ++i) {
    const Scan s = store.scan(i);
    EXPECT_EQ(s.angle_min_rad, want[i]);
    ASSERT_EQ(s.size(), static_cast<std::size_t>(want[i] + 1));
    EXPECT_EQ(s.ranges_m.back(), want[i]);
  }
}

TEST(ScanStore, CopiesShareReadingsUntilOneGrows) {
  ScanStore a;
  a.append(0.0, 1.0, std::nullopt, std::vector<float>{1.0f, 2.0f});
  const ScanStore b = a;  // shares a's readings
  a.append(0.0, 1.0, std::nullopt, std::vector<float>(1000, 7.0f));
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b.scan(0).ranges_m, (std::vector<double>{1.0, 2.0}));
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a.scan(0).ranges_m, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(a.scan(1).ranges_m, std::vector<double>(1000, 7.0));
  EXPECT_GT(a.bytes(), 1002 * sizeof(float));
}

TEST(ScanStore, AChunkedStoreKeepsEveryScanAcrossItsChunks) {
  // Chunks of 2,000 readings: a 1081-beam scan fits once per chunk, a 300-beam one six times,
  // and a scan larger than a chunk gets a chunk of its own size.
  ScanStore store;
  store.setChunkReadings(2000);
  std::vector<std::vector<float>> written;
  for (int i = 0; i < 40; ++i) {
    std::vector<float> r = hokuyoRanges(static_cast<float>(i));
    r.resize(i % 3 == 0 ? 1081 : i % 3 == 1 ? 300 : 2500, static_cast<float>(i));
    store.append(kMin270, kInc270, i % 2 ? std::optional<double>(30.0) : std::nullopt, r);
    written.push_back(std::move(r));
    if (i == 20) {
      // A copy taken while it grows reads as it was; the store goes on in chunks of its own.
      const ScanStore copy = store;
      store.append(kMin270, kInc270, 30.0, written.back());
      ASSERT_EQ(copy.size(), 21u);
      expectSameReadings(copy.scan(20), written[20]);
      written.push_back(written.back());
    }
  }
  ASSERT_EQ(store.size(), written.size());
  std::size_t readings = 0;
  for (std::size_t i = 0; i < written.size(); ++i) {
    expectSameReadings(store.scan(i), written[i]);
    readings += written[i].size();
  }
  // The readings and a few words of geometry a scan: the chunks' spare room is not counted.
  EXPECT_GE(store.bytes(), readings * sizeof(float));
  EXPECT_LE(store.bytes(), readings * sizeof(float) + written.size() * 64);
  EXPECT_EQ(store.scan(1).range_max_m, std::optional<double>(30.0));
  EXPECT_FALSE(store.scan(0).range_max_m.has_value());
}

apfm::Run compactRun() {
  apfm::Run run;
  run.frames.resize(3);
  for (int k = 0; k < 3; ++k) {
    run.frames[static_cast<std::size_t>(k)].time_s = 0.1 * k;
    run.scans.append(kMin270, kInc270, 10.0, hokuyoRanges(static_cast<float>(k)));
  }
  return run;
}

TEST(RunScans, FrameAtExpandsAStoredScanIntoTheScratch) {
  const apfm::Run run = compactRun();
  Frame scratch;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_FALSE(run.frames[k].scan);
    EXPECT_TRUE(run.hasScan(k));
    EXPECT_TRUE(run.isStored(k));
    const Frame& f = run.frameAt(k, scratch);
    EXPECT_EQ(&f, &scratch);
    ASSERT_TRUE(f.scan);
    expectSameReadings(*f.scan, hokuyoRanges(static_cast<float>(k)));
    EXPECT_EQ(f.time_s, run.frames[k].time_s);
  }
}

TEST(RunScans, AFramesOwnScanComesFirstAndFramesPastTheStoreHaveNone) {
  apfm::Run run = compactRun();
  Scan own;
  own.increment_rad = 1.0;
  own.ranges_m = {0.123456789};  // a double no float holds
  run.frames[1].scan = own;
  run.frames.emplace_back();
  Frame scratch;
  EXPECT_EQ(&run.frameAt(1, scratch), &run.frames[1]);
  EXPECT_EQ(run.frameAt(1, scratch).scan->ranges_m, own.ranges_m);
  EXPECT_FALSE(run.isStored(3));
  EXPECT_FALSE(run.hasScan(3));
  EXPECT_EQ(&run.frameAt(3, scratch), &run.frames[3]);
  EXPECT_FALSE(run.frames[3].scan);
}

TEST(RunScans, ExpandScansMakesAPlainRun) {
  apfm::Run run = compactRun();
  const apfm::Run copy = run;  // shares the readings; unchanged by the expansion
  run.expandScans();
  EXPECT_TRUE(run.scans.empty());
  for (std::size_t k = 0; k < 3; ++k) {
    ASSERT_TRUE(run.frames[k].scan);
    expectSameReadings(*run.frames[k].scan, hokuyoRanges(static_cast<float>(k)));
    EXPECT_EQ(run.frames[k].scan->range_max_m, 10.0);
    EXPECT_TRUE(copy.isStored(k));
  }
  // A plain run's frames are themselves.
  Frame scratch;
  EXPECT_EQ(&run.frameAt(2, scratch), &run.frames[2]);
}

// A long bag's store (here 9 MB of readings, past the large-page allocator's 4 MB) holds every
// scan as a short one does; the block is aligned for huge pages.
TEST(ScanStore, AStoreOfManyMegabytesKeepsEveryScan) {
  ScanStore store;
  constexpr std::size_t kScans = 2200;
  store.reserve(kScans, kScans * 1081);
  for (std::size_t i = 0; i < kScans; ++i) {
    store.append(kMin270, kInc270, 30.0, hokuyoRanges(static_cast<float>(i)));
  }
  ASSERT_EQ(store.size(), kScans);
  EXPECT_GE(store.bytes(), kScans * 1081 * sizeof(float));
  for (const std::size_t i : {std::size_t{0}, std::size_t{1234}, kScans - 1}) {
    expectSameReadings(store.scan(i), hokuyoRanges(static_cast<float>(i)));
  }
  // Room reserved and never filled goes back to the system; the scans, and scans appended
  // into that room after, read as they were written.
  ScanStore spare;
  spare.reserve(kScans, kScans * 1081);
  for (std::size_t i = 0; i < 100; ++i) {
    spare.append(kMin270, kInc270, 30.0, hokuyoRanges(static_cast<float>(i)));
  }
  spare.releaseSpare();
  spare.append(kMin270, kInc270, 30.0, hokuyoRanges(100.0f));
  for (const std::size_t i : {std::size_t{0}, std::size_t{99}, std::size_t{100}}) {
    expectSameReadings(spare.scan(i), hokuyoRanges(static_cast<float>(i)));
  }
  // Stores joined share their readings: each reads as it did, and the joined one has both.
  ScanStore joined = spare;
  joined.append(store);
  ASSERT_EQ(joined.size(), 101 + kScans);
  expectSameReadings(joined.scan(100), hokuyoRanges(100.0f));
  expectSameReadings(joined.scan(101 + 1234), hokuyoRanges(1234.0f));
  joined.append(kMin270, kInc270, 30.0, hokuyoRanges(7.0f));  // into a buffer of its own
  expectSameReadings(joined.scan(101 + kScans), hokuyoRanges(7.0f));
  EXPECT_EQ(spare.size(), 101u);
  expectSameReadings(store.scan(kScans - 1), hokuyoRanges(static_cast<float>(kScans - 1)));

  std::vector<float, LargePageAllocator<float>> big(3 << 20, 1.5f);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % LargePageAllocator<float>::kHugePage,
            0u);
  big.resize(6 << 20, 2.5f);  // grows into a new large block: the old one freed as large
  EXPECT_EQ(big[(3 << 20) - 1], 1.5f);
  EXPECT_EQ(big.back(), 2.5f);
  std::vector<float, LargePageAllocator<float>> small(10, 1.0f);  // plain operator new
  EXPECT_EQ(small[9], 1.0f);
}

}  // namespace
}  // namespace apfm
