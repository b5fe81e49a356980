// bag::writeResolvedRecording to MCAP solves and encodes chunks on many threads, from the
// planner's solutions: its messages must be those of resolveRun's run written frame by frame.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "apfm/bag/mcap_reader.h"
#include "apfm/bag/mcap_recording_writer.h"
#include "apfm/bag/recording_file.h"
#include "apfm/error.h"
#include "apfm/run_resolver.h"
#include "temp_files.h"

namespace apfm::bag {
namespace {

constexpr std::size_t kBeams = 90;
constexpr std::size_t kStored = 1200;  // frames 0 .. 1199: float32 scans in the run's store
constexpr std::size_t kOwn = 200;      // then frames with scans of their own
constexpr std::size_t kBare = 100;     // then frames without scans, their fields recorded

std::vector<float> ranges(std::size_t frame) {
  std::vector<float> r(kBeams);
  for (std::size_t b = 0; b < kBeams; ++b) {
    // Obstacles that move from frame to frame, some beams without a return.
    const double phase = 0.05 * static_cast<double>(frame) + 0.3 * static_cast<double>(b);
    r[b] = static_cast<float>(1.2 + 0.9 * std::sin(phase) + 0.4 * std::cos(3.0 * phase));
    if ((frame + b) % 17 == 0) r[b] = std::nanf("");
  }
  return r;
}

// A long run of every kind of frame: stored scans, own scans, none (fields kept); poses from
// frame 10 on; a clock.
apfm::Run longRun() {
  apfm::Run run;
  run.start_time_ns = 1'700'000'000'000'000'000;
  const double increment = 2.0 * M_PI / static_cast<double>(kBeams);
  for (std::size_t i = 0; i < kStored + kOwn + kBare; ++i) {
    Frame f;
    f.time_s = 0.1 * static_cast<double>(i);
    if (i >= 10) f.pose_world = Pose2D{0.01 * static_cast<double>(i), -0.5, 0.002 * i};
    const std::vector<float> r = ranges(i);
    if (i < kStored) {
      run.scans.append(-M_PI, increment, 3.5, r);
    } else if (i < kStored + kOwn) {
      Scan s;
      s.angle_min_rad = -M_PI;
      s.increment_rad = increment;
      s.range_max_m = 3.5;
      s.ranges_m.assign(r.begin(), r.end());
      f.scan = s;
    } else {
      for (std::size_t b = 0; b < kBeams; ++b) {
        const double deg = -180.0 + 4.0 * static_cast<double>(b);
        f.repulsive.push_back({deg, 0.1 * static_cast<double>(b % 7)});
        f.attractive.push_back({deg, 1.0 - std::cos(deg * M_PI / 180.0)});
        f.total.push_back({deg, f.repulsive.back().magnitude + f.attractive.back().magnitude});
      }
      f.safe_angle_deg = (i % 3 == 0) ? 8.0 : -16.0;
    }
    run.frames.push_back(std::move(f));
  }
  return run;
}

using Message = std::tuple<std::string, std::int64_t, std::string>;

std::vector<Message> messagesOf(const std::string& path) {
  McapReader mcap(path);
  const BagInfo& info = mcap.info();
  std::vector<Message> out;
  mcap.readMessages(
      std::vector<bool>(info.topics.size(), true),
      [&](const BagMessage& m) {
        out.emplace_back(info.topics[m.topic].name, m.log_time_ns,
                         std::string(reinterpret_cast<const char*>(m.data.data()), m.data.size()));
      },
      nullptr, nullptr);
  return out;
}

TEST(ResolvedRecording, ChunksSolvedOnThreadsAreResolveRunsRecording) {
  apfm::test::TempDir dir;
  const apfm::Run run = longRun();
  Parameters params;
  params.range_max = 3.5;
  const std::string solved_path = dir.file("solved.mcap");
  const ResolvedRecording out = writeResolvedRecording(solved_path, run, params, "long");

  const apfm::Run reference = resolveRun(run, params, "long");
  const std::string reference_path = dir.file("reference.mcap");
  writeMcapRecording(reference_path, reference);

  EXPECT_EQ(out.frames, run.frames.size());
  EXPECT_EQ(out.changed_safe_direction, changedSafeDirections(run, reference));
  EXPECT_GT(out.changed_safe_direction.size(), kStored / 2);
  EXPECT_EQ(out.warnings, reference.warnings);
  ASSERT_EQ(out.warnings.size(), 1u);
  EXPECT_NE(out.warnings[0].find("100 frames have no scan"), std::string::npos);

  const std::vector<Message> got = messagesOf(solved_path);
  const std::vector<Message> want = messagesOf(reference_path);
  // A scan and fields a frame with a scan, fields alone without, a pose from frame 10.
  const std::size_t n = run.frames.size();
  EXPECT_EQ(want.size(), (kStored + kOwn) + n + (n - 10));
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    ASSERT_EQ(got[k], want[k]) << "message " << k << " on " << std::get<0>(want[k]);
  }
  EXPECT_EQ(McapReader(solved_path).metadata(), McapReader(reference_path).metadata());
  const BagInfo a = McapReader(solved_path).info(), b = McapReader(reference_path).info();
  EXPECT_EQ(a.messages, b.messages);
  EXPECT_EQ(a.start_time_ns, b.start_time_ns);
  EXPECT_EQ(a.end_time_ns, b.end_time_ns);
  EXPECT_TRUE(McapReader(solved_path).indexed());
  EXPECT_TRUE(McapReader(solved_path).damage().empty());
}

TEST(ResolvedRecording, ARunWithoutScansOrWithBadParametersWritesNothing) {
  apfm::test::TempDir dir;
  apfm::Run bare = longRun();
  bare.frames.erase(bare.frames.begin(), bare.frames.begin() + kStored + kOwn);
  bare.scans = ScanStore{};
  const std::string path = dir.file("out.mcap");
  EXPECT_THROW(writeResolvedRecording(path, bare, Parameters{}, "bare"), Error);
  Parameters bad;
  bad.range_max = -1.0;
  EXPECT_THROW(writeResolvedRecording(path, longRun(), bad, "long"), Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace apfm::bag
