#include "apfm/sim/recorder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/room_file.h"
#include "temp_files.h"

namespace apfm::sim {
namespace {

std::string record(const std::string& room_path, const Parameters& params, const std::string& out) {
  const Room room = readRoomFile(room_path);
  Navigator nav(room, params);
  Recorder rec(params, roomToJson(room));
  rec.openJournal(out);
  while (true) {
    const bool more = nav.step();
    rec.addFrame(nav.frames().back());
    if (!more) break;
  }
  rec.finish(std::string(statusName(nav.status())), nav.pose());
  rec.write(out);
  std::ifstream in(out, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Recorder, RecordingReadsBackWithTheForcesReader) {
  test::TempDir dir;
  const std::string out = dir.file("run.json");
  Parameters params;
  params.max_steps = 12;
  record(APFM_SAMPLES_DIR "/rooms/corridor.json", params, out);
  EXPECT_FALSE(std::filesystem::exists(Recorder::journalPath(out)));
  const apfm::Run run = readForcesFile(out);
  ASSERT_EQ(run.frames.size(), 12u);
  ASSERT_TRUE(run.meta.has_value());
  EXPECT_EQ(run.meta->format, "apfm-recording");
  EXPECT_EQ(run.meta->status, "max_steps");
  ASSERT_TRUE(run.meta->parameters.has_value());
  EXPECT_EQ(*run.meta->parameters, params);
  EXPECT_EQ(run.meta->room, roomToJson(readRoomFile(APFM_SAMPLES_DIR "/rooms/corridor.json")));
  ASSERT_TRUE(run.meta->final_pose.has_value());
  const Frame& f = run.frames[3];
  ASSERT_TRUE(f.time_s && f.pose_world && f.safe_angle_deg && f.obstacles && f.scan);
  EXPECT_DOUBLE_EQ(*f.time_s, 3.0);
  EXPECT_EQ(f.total.size(), 360u);
  EXPECT_EQ(f.scan->size(), 360u);
  const nlohmann::json doc = readJsonFile(out);
  EXPECT_TRUE(doc.contains("forces"));
  EXPECT_TRUE(doc.contains("lidar"));
}

TEST(Recorder, SameInputsGiveByteIdenticalRecordings) {
  test::TempDir dir;
  Parameters params;
  params.lidar_noise_sigma = 0.01;
  params.seed = 5;
  const std::string a =
      record(APFM_SAMPLES_DIR "/rooms/cluttered.json", params, dir.file("a.json"));
  const std::string b =
      record(APFM_SAMPLES_DIR "/rooms/cluttered.json", params, dir.file("b.json"));
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
}

TEST(Recorder, JournalHoldsEveryFrameUntilTheFinalWrite) {
  test::TempDir dir;
  const std::string out = dir.file("run.json");
  Parameters params;
  const Room room = readRoomFile(APFM_SAMPLES_DIR "/rooms/corridor.json");
  Navigator nav(room, params);
  Recorder rec(params, roomToJson(room));
  rec.openJournal(out);
  for (int i = 0; i < 3; ++i) {
    nav.step();
    rec.addFrame(nav.frames().back());
  }
  // As a killed run would leave it: a header line and one line per frame, no recording.
  EXPECT_FALSE(std::filesystem::exists(out));
  std::ifstream in(Recorder::journalPath(out));
  std::string line;
  std::vector<nlohmann::json> lines;
  while (std::getline(in, line)) lines.push_back(parseJsonText(line, "journal"));
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0]["format"], "apfm-journal");
  EXPECT_EQ(lines[0]["room"], roomToJson(room));
  EXPECT_EQ(lines[3]["frame"], 2);
  EXPECT_EQ(lines[3]["forces"], frameToJson(nav.frames()[2]));
  EXPECT_EQ(lines[3]["lidar"]["samples"].size(), 360u);
}

TEST(Recorder, FailedWriteKeepsTheJournal) {
  test::TempDir dir;
  const std::string out = dir.file("run.json");
  Recorder rec(Parameters{}, nlohmann::json::object());
  rec.openJournal(out);
  std::filesystem::create_directory(out);  // the output path is a folder: the write fails
  EXPECT_THROW(rec.write(out), apfm::Error);
  EXPECT_TRUE(std::filesystem::exists(Recorder::journalPath(out)));
}

}  // namespace
}  // namespace apfm::sim
