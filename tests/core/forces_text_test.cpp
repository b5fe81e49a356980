#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "apfm/angles.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"
#include "apfm/planner.h"

namespace apfm {
namespace {

// The streamed text is what the document would dump: every layout rule, every number.
void expectSameText(const Run& run) {
  EXPECT_EQ(forcesFileText(run), runToJson(run).dump() + "\n");
  for (const Frame& f : run.frames) {
    std::string frame_text;
    appendFrameJson(frame_text, f);
    EXPECT_EQ(frame_text, frameToJson(f).dump());
    if (f.scan) {
      std::string lidar_text;
      appendLidarJson(lidar_text, *f.scan, 6.0);
      EXPECT_EQ(lidar_text, lidarToJson(*f.scan, 6.0).dump());
    }
  }
}

TEST(ForcesText, RecordingsReadBackWriteTheSameBytes) {
  expectSameText(readForcesFile(APFM_SAMPLES_DIR "/runs/paper_room.json"));
  expectSameText(readForcesFile(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json"));
  expectSameText(readForcesFile(APFM_SAMPLES_DIR "/paper_node/paper_node_0_359.json"));
}

// writeForcesFile streams through a buffer of its own: a run many times that buffer's size comes
// out byte for byte as the text in one piece.
TEST(ForcesText, StreamedFileIsTheWholeText) {
  const apfm::Run one = readForcesFile(APFM_SAMPLES_DIR "/runs/paper_room.json");
  apfm::Run run = one;
  while (run.frames.size() < 200) {
    run.frames.insert(run.frames.end(), one.frames.begin(), one.frames.end());
  }
  const std::string path = testing::TempDir() + "/streamed_forces.json";
  writeForcesFile(path, run);
  const std::string text = forcesFileText(run);
  ASSERT_GT(text.size(), 4u * 1024 * 1024);
  EXPECT_EQ(readTextFile(path, text.size() + 1), text);
  std::filesystem::remove(path);
}

TEST(ForcesText, AwkwardNumbersAndEmptyParts) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  apfm::Run run;
  Frame odd;
  odd.repulsive = {{-179.0, 0.0},
                   {0.5, -0.0},
                   {1e-300, 1e300},
                   {3.0, nan},
                   {4.0, inf},
                   {5.0, 0.1 + 0.2},
                   {6.0, 123456789012345678.0},
                   {7.0, 5e-324}};
  odd.total = {{0.0, 1.0 / 3.0}};
  odd.time_s = 2.5;
  odd.pose_world = Pose2D{0.1, -0.0, degToRad(-90.0)};
  odd.safe_angle_deg = -12.0;
  odd.obstacles = std::vector<Obstacle>{};
  Scan scan;
  scan.angle_min_rad = degToRad(-179.0);
  scan.increment_rad = degToRad(1.0);
  scan.ranges_m = {1.0, nan, 7.0, 0.0, 2.25};
  odd.scan = scan;
  run.frames.push_back(odd);
  run.frames.push_back(Frame{});  // nothing but three empty series, no scan
  expectSameText(run);

  // A frame as the planner makes it, obstacles included, and the meta of a recording.
  Scan two = scan;
  two.ranges_m.assign(360, 2.0);
  for (int i = 170; i < 190; ++i) two.ranges_m[static_cast<std::size_t>(i)] = 0.6;
  const Parameters params;
  run.frames.push_back(frameFromSolution(two, makePlanner(params)->solve(two)));
  RecordingMeta meta;
  meta.parameters = params;
  meta.room = {{"start", {{"x", 0}, {"y", 0.5}}},
               {"obstacles", nlohmann::json::array()},
               {"name", "a \"quoted\" room\n"}};
  meta.status = "reached";
  meta.final_pose = Pose2D{1, 2, 3};
  run.meta = meta;
  expectSameText(run);
}

}  // namespace
}  // namespace apfm
