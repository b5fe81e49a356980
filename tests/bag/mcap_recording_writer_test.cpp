#include "apfm/bag/mcap_recording_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "apfm/angles.h"
#include "apfm/bag/cdr_writer.h"
#include "apfm/bag/recording_file.h"
#include "apfm/bag/recording_messages.h"
#include "apfm/bag/recording_schemas.h"
#include "apfm/bag/ros_messages.h"
#include "apfm/bag/run_reader.h"
#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "mcap_file.h"
#include "temp_files.h"

namespace apfm::bag {
namespace {

using test::le;

template <typename T>
T at(const std::string& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

TEST(RecordingMessages, LaserScanLayoutAndNoReturnAsInfinity) {
  Scan scan;
  scan.angle_min_rad = -1.0;
  scan.increment_rad = 0.5;
  scan.ranges_m = {1.0, std::nan(""), 7.0, -1.0, 6.0};
  std::string out;
  encodeLaserScan(out, scan, 3'250'000'000ULL, 6.0);
  EXPECT_EQ(at<std::int32_t>(out, 4), 3);
  EXPECT_EQ(at<std::uint32_t>(out, 8), 250'000'000u);
  EXPECT_EQ(at<std::uint32_t>(out, 12), 10u);  // "base_scan" and its NUL
  EXPECT_EQ(out.substr(16, 10), std::string("base_scan\0", 10));
  // Seven float32 from 28 (26 aligned to 4).
  EXPECT_EQ(at<float>(out, 28), -1.0f);
  EXPECT_EQ(at<float>(out, 32), 1.0f);  // angle_max: the last beam's
  EXPECT_EQ(at<float>(out, 36), 0.5f);
  EXPECT_EQ(at<float>(out, 52), 6.0f);  // range_max
  ASSERT_EQ(at<std::uint32_t>(out, 56), 5u);
  const float inf = std::numeric_limits<float>::infinity();
  const float want[] = {1.0f, inf, inf, inf, 6.0f};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(at<float>(out, 60 + 4 * i), want[i]) << i;
  EXPECT_EQ(at<std::uint32_t>(out, 80), 0u);  // no intensities
  EXPECT_EQ(out.size(), 84u);
}

TEST(RecordingMessages, FieldsLayoutWithObstacles) {
  Frame f;
  f.scan = Scan{0.0, degToRad(90.0), {1.0, 2.0, 3.0, 4.0}, 6.0};
  for (int i = 0; i < 4; ++i) {
    f.repulsive.push_back({90.0 * i, 1.0 + i});
    f.attractive.push_back({90.0 * i, 10.0 + i});
    f.total.push_back({90.0 * i, 100.0 + i});
  }
  f.safe_angle_deg = 90.0;
  Obstacle o;
  o.center_rad = 0.25;
  o.first_beam = 3;
  o.count = 2;
  f.obstacles = std::vector<Obstacle>{o};
  std::string out;
  encodeFields(out, f, 0);
  // header: stamp 4..11, frame_id 12..25; angle_min at 28 (26 aligned to 8 from 4).
  EXPECT_EQ(at<double>(out, 28), 0.0);
  EXPECT_DOUBLE_EQ(at<double>(out, 36), degToRad(90.0));
  // Layout 2: each field a count and four float32, no padding between them.
  ASSERT_EQ(at<std::uint32_t>(out, 44), 4u);
  EXPECT_EQ(at<float>(out, 48), 1.0f);
  EXPECT_EQ(at<float>(out, 48 + 12), 4.0f);
  ASSERT_EQ(at<std::uint32_t>(out, 64), 4u);
  EXPECT_EQ(at<float>(out, 68), 10.0f);
  ASSERT_EQ(at<std::uint32_t>(out, 84), 4u);
  EXPECT_EQ(at<float>(out, 88 + 12), 103.0f);
  const std::size_t safe = 108;  // 104 aligned to 8 from the header's end
  EXPECT_DOUBLE_EQ(at<double>(out, safe), degToRad(90.0));
  ASSERT_EQ(at<std::uint32_t>(out, safe + 8), 1u);
  EXPECT_EQ(at<double>(out, safe + 16), 0.25);  // 120 -> 124: obstacle fields on 8
  EXPECT_EQ(at<std::uint32_t>(out, safe + 16 + 40), 3u);
  EXPECT_EQ(at<std::uint32_t>(out, safe + 16 + 44), 2u);
  EXPECT_EQ(out.size(), safe + 16 + 48);
  // And it decodes as the layout its schema says.
  const auto bytes = std::as_bytes(std::span(out.data(), out.size()));
  ASSERT_TRUE(fieldsAreFloat32(kFieldsDefinition));
  EXPECT_FALSE(fieldsAreFloat32(kFieldsDefinitionFloat64));
  const FieldsMessage m = decodeFields(bytes, true);
  EXPECT_EQ(m.total, (std::vector<double>{100.0, 101.0, 102.0, 103.0}));
  EXPECT_EQ(m.obstacles.at(0).first_beam, 3u);
}

// Files of layout 1 (float64 fields, written before layout 2) still load.
TEST(RecordingMessages, Float64FieldsOfLayout1Decode) {
  const double values[] = {0.1, 0.2};
  std::string out;
  CdrWriter w(out);
  w.int32(1);
  w.uint32(0);
  w.string("base_scan");
  w.float64(-1.0);
  w.float64(0.5);
  for (int i = 0; i < 3; ++i) w.float64Sequence(values);
  w.float64(0.25);
  w.sequenceLength(0);
  const FieldsMessage m = decodeFields(std::as_bytes(std::span(out.data(), out.size())), false);
  EXPECT_EQ(m.repulsive, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(m.total, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(m.safe_angle_rad, 0.25);
}

TEST(RecordingMessages, IrregularPaperNodeFieldsLandOnTheirBeams) {
  // A paper-node frame: no scan, the attractive field a single sample, 0..359 angles.
  Frame f;
  for (int a = 0; a < 360; ++a) f.total.push_back({static_cast<double>(a), a * 0.5});
  f.repulsive = f.total;
  f.attractive = {{350.0, 19.87}};
  const FieldGrid grid = fieldGrid(f);
  EXPECT_EQ(grid.count, 360u);
  EXPECT_DOUBLE_EQ(radToDeg(grid.increment_rad), 1.0);
  const std::vector<double> attractive = resampleField(f.attractive, grid);
  for (std::size_t i = 0; i < attractive.size(); ++i) {
    if (i == 350) {
      EXPECT_EQ(attractive[i], 19.87);
    } else {
      EXPECT_TRUE(std::isnan(attractive[i])) << i;
    }
  }
  EXPECT_EQ(resampleField(f.total, grid)[359], 359 * 0.5);

  // On a -179..180 scan, an angle of 350 is -10: beam 169.
  f.scan = Scan{degToRad(-179.0), degToRad(1.0), std::vector<double>(360, 2.0), 6.0};
  const std::vector<double> on_scan = resampleField(f.attractive, fieldGrid(f));
  EXPECT_EQ(on_scan[169], 19.87);
  EXPECT_EQ(resampleField(f.total, fieldGrid(f))[0], 181 * 0.5);
}

TEST(RecordingMessages, SceneUpdateDrawsWallsBoxesAndCylinders) {
  const nlohmann::json room =
      sim::roomToJson(sim::readRoomFile(APFM_SAMPLES_DIR "/rooms/cluttered.json"));
  const nlohmann::json update = nlohmann::json::parse(sceneUpdateJson(room, 0));
  ASSERT_GE(update["entities"].size(), 1u);
  const nlohmann::json& e = update["entities"][0];
  EXPECT_EQ(e["frame_id"], "world");
  std::size_t cylinders = 0, others = 0;
  for (const auto& o : room["obstacles"]) (o["type"] == "cylinder" ? cylinders : others)++;
  EXPECT_GT(cylinders, 0u);
  EXPECT_EQ(e["cylinders"].size(), cylinders);
  EXPECT_EQ(e["cubes"].size(), others + (room.contains("room") ? 4 : 0));
  // The schema is JSON and names every member the entity has.
  const nlohmann::json schema = nlohmann::json::parse(sceneUpdateJsonSchema());
  const auto& props = schema["properties"]["entities"]["items"]["properties"];
  for (const auto& [key, value] : e.items()) EXPECT_TRUE(props.contains(key)) << key;
}

apfm::Run simulate(const std::string& room_path, int steps) {
  const sim::Room room = sim::readRoomFile(room_path);
  Parameters params;
  params.max_steps = steps;
  sim::Navigator nav(room, params);
  nav.run();
  apfm::Run run;
  run.frames = nav.frames();
  run.meta = RecordingMeta{};
  run.meta->parameters = params;
  run.meta->room = sim::roomToJson(room);
  run.meta->status = std::string(sim::statusName(nav.status()));
  run.meta->final_pose = nav.pose();
  return run;
}

TEST(McapRecordingWriter, HeaderChannelsSchemasAndTheMetadataRecord) {
  apfm::test::TempDir dir;
  const apfm::Run run = simulate(APFM_SAMPLES_DIR "/rooms/corridor.json", 5);
  const std::string path = dir.file("run.mcap");
  writeMcapRecording(path, run);
  const std::string bytes = test::readBytes(path);
  std::vector<std::string> topics, schemas;
  std::string meta;
  for (const auto& r : test::records(bytes)) {
    std::size_t at = 2;
    if (r.opcode == 0x01) {
      at = 0;
      EXPECT_EQ(test::str(r.content, at), "ros2");
      EXPECT_EQ(test::str(r.content, at), std::string("apfm-plotter ") + APFM_VERSION);
    } else if (r.opcode == 0x03) {
      schemas.push_back(test::str(r.content, at));
    } else if (r.opcode == 0x04) {
      at = 4;
      topics.push_back(test::str(r.content, at));
    } else if (r.opcode == 0x0C) {
      at = 0;
      EXPECT_EQ(test::str(r.content, at), "apfm");
      at += 4;
      EXPECT_EQ(test::str(r.content, at), "meta");
      meta = test::str(r.content, at);
    }
  }
  // Each twice: in the data section and in the summary.
  EXPECT_EQ(topics,
            (std::vector<std::string>{"/apfm/fields", "/apfm/room", "/scan", "/apfm/pose",
                                      "/apfm/fields", "/apfm/room", "/scan", "/apfm/pose"}));
  EXPECT_EQ(schemas.size(), 8u);
  EXPECT_EQ(nlohmann::json::parse(meta), runToJson(run)["meta"]);
}

TEST(McapRecordingWriter, TheDefinitionsHoldTheirDependencies) {
  for (const std::string_view text : {kLaserScanDefinition, kFieldsDefinition}) {
    EXPECT_NE(text.find("\nMSG: std_msgs/Header\n"), std::string_view::npos);
    EXPECT_NE(text.find("\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"),
              std::string_view::npos);
  }
  EXPECT_NE(kFieldsDefinition.find("\nMSG: apfm_msgs/Obstacle\n"), std::string_view::npos);
  for (const char* dep : {"geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion"})
    EXPECT_NE(kPoseStampedDefinition.find(std::string("\nMSG: ") + dep + "\n"), std::string::npos);
  EXPECT_EQ(std::string(kFieldsDefinition).find(std::string(80, '=') + "\n"),
            kFieldsDefinition.find("\nMSG: apfm_msgs") - 80);
}

// The Recorder streams an MCAP output frame by frame; the file is the one the whole run gives.
TEST(McapRecordingWriter, StreamedRecordingIsTheWholeRunsFile) {
  apfm::test::TempDir dir;
  const sim::Room room = sim::readRoomFile(APFM_SAMPLES_DIR "/rooms/cluttered.json");
  Parameters params;
  params.max_steps = 150;
  sim::Navigator nav(room, params);
  sim::Recorder recorder(params, sim::roomToJson(room));
  const std::string streamed = dir.file("streamed.mcap");
  recorder.stream(streamed);
  while (true) {
    const bool more = nav.step();
    recorder.addFrame(nav.frames().back());
    if (!more) break;
  }
  recorder.finish(std::string(sim::statusName(nav.status())), nav.pose());
  EXPECT_TRUE(recorder.run().frames.empty());  // streamed, not kept
  EXPECT_FALSE(std::filesystem::exists(streamed));
  recorder.write(streamed);

  apfm::Run whole;
  whole.frames = nav.frames();
  whole.meta = recorder.run().meta;
  const std::string written = dir.file("whole.mcap");
  writeRecording(written, whole);
  const std::string a = test::readBytes(streamed), b = test::readBytes(written);
  EXPECT_GT(a.size(), 100000u);
  EXPECT_EQ(a, b);
}

TEST(RecordingFile, TheExtensionChoosesTheFormat) {
  EXPECT_EQ(recordingFormatFor("a/b.json"), RecordingFormat::kJson);
  EXPECT_EQ(recordingFormatFor("b.MCAP"), RecordingFormat::kMcap);
  EXPECT_EQ(apfm::test::errorOf([] { recordingFormatFor("run.bag"); }),
            "run.bag: unknown recording format '.bag' (want .json or .mcap)");
  EXPECT_EQ(apfm::test::errorOf([] { recordingFormatFor("run"); }),
            "run: unknown recording format '' (want .json or .mcap)");
  apfm::test::TempDir dir;
  EXPECT_THROW(writeRecording(dir.file("x.txt"), apfm::Run{}), apfm::Error);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(RecordingFile, JsonRecordingsAreCompact) {
  apfm::test::TempDir dir;
  const apfm::Run run = simulate(APFM_SAMPLES_DIR "/rooms/corridor.json", 3);
  writeRecording(dir.file("run.json"), run);
  const std::string text = test::readBytes(dir.file("run.json"));
  EXPECT_EQ(text, runToJson(run).dump() + "\n");
  EXPECT_EQ(text.find('\n'), text.size() - 1);
}

TEST(RecordingFile, AFailedWriteLeavesTheOldFile) {
  apfm::test::TempDir dir;
  const std::string path = dir.write("run.mcap", "old");
  std::filesystem::create_directory(dir.file("blocked.mcap"));
  const apfm::Run run = simulate(APFM_SAMPLES_DIR "/rooms/corridor.json", 3);
  EXPECT_THROW(writeRecording(dir.file("blocked.mcap"), run), apfm::Error);
  EXPECT_THROW(writeRecording(dir.file("nofolder/run.mcap"), run), apfm::Error);
  EXPECT_EQ(test::readBytes(path), "old");
}

}  // namespace
}  // namespace apfm::bag

namespace apfm::bag {
namespace {

// What we write, our reader reads back as the recording it is (not as a foreign bag): the meta,
// and frame by frame the fields and the scan to float32 (layout 2), pose, time, safe angle,
// obstacles exactly.
TEST(McapRecordingWriter, OurReaderLoadsItAsTheRecordingItIs) {
  apfm::test::TempDir dir;
  const apfm::Run run = simulate(APFM_SAMPLES_DIR "/rooms/cluttered.json", 40);
  const std::string path = dir.file("run.mcap");
  writeRecording(path, run);
  const apfm::Run back = loadRun(path);
  ASSERT_TRUE(back.meta.has_value());
  apfm::Run back_meta, run_meta;
  back_meta.meta = back.meta;
  run_meta.meta = run.meta;
  EXPECT_EQ(runToJson(back_meta), runToJson(run_meta));
  EXPECT_TRUE(back.warnings.empty());
  ASSERT_EQ(back.frames.size(), run.frames.size());
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    const Frame& a = run.frames[i];
    const Frame& b = back.frames[i];
    SCOPED_TRACE("frame " + std::to_string(i));
    for (const auto& [x, y] :
         {std::pair{&a.repulsive, &b.repulsive}, std::pair{&a.attractive, &b.attractive},
          std::pair{&a.total, &b.total}}) {
      ASSERT_EQ(x->size(), y->size());
      for (std::size_t k = 0; k < x->size(); ++k) {
        EXPECT_EQ(static_cast<double>(static_cast<float>((*x)[k].magnitude)), (*y)[k].magnitude);
        EXPECT_NEAR(wrapAngleDeg((*x)[k].angle_deg - (*y)[k].angle_deg), 0.0, 1e-9);
      }
    }
    ASSERT_TRUE(b.time_s && b.pose_world && b.safe_angle_deg && b.obstacles && b.scan);
    EXPECT_NEAR(*b.time_s, *a.time_s, 1e-9);
    EXPECT_EQ(b.pose_world->x_m, a.pose_world->x_m);
    EXPECT_EQ(b.pose_world->y_m, a.pose_world->y_m);
    EXPECT_NEAR(wrapAngle(b.pose_world->yaw_rad - a.pose_world->yaw_rad), 0.0, 1e-12);
    EXPECT_NEAR(*b.safe_angle_deg, *a.safe_angle_deg, 1e-9);
    ASSERT_EQ(b.obstacles->size(), a.obstacles->size());
    for (std::size_t k = 0; k < a.obstacles->size(); ++k) {
      EXPECT_EQ((*b.obstacles)[k].distance_m, (*a.obstacles)[k].distance_m);
      EXPECT_EQ((*b.obstacles)[k].first_beam, (*a.obstacles)[k].first_beam);
      EXPECT_EQ((*b.obstacles)[k].count, (*a.obstacles)[k].count);
    }
    ASSERT_EQ(b.scan->size(), a.scan->size());
    for (std::size_t k = 0; k < a.scan->size(); ++k) {
      const double r = a.scan->ranges_m[k];
      if (std::isfinite(r) && r > 0.0 && r <= 6.0) {
        EXPECT_EQ(b.scan->ranges_m[k], static_cast<double>(static_cast<float>(r)));
      }
    }
  }
}

TEST(McapRecordingWriter, ADwaRunsCommandsAndDebugValuesComeBack) {
  // A velocity method's frames have no safe direction: their applied (v, w) and the debug
  // values are on /apfm/decision, and both recordings read back the same.
  apfm::test::TempDir dir;
  apfm::Run run = simulate(APFM_SAMPLES_DIR "/rooms/cluttered.json", 3);
  run.frames[1].debug = {{"zeta", 2.5}, {"alpha", -1e-300}};  // order kept, not sorted
  for (Frame& f : run.frames) {
    f.safe_angle_deg.reset();
    f.command_v_mps = 0.25;
    f.command_w_rad_s = -0.125 * static_cast<double>(f.debug.size() + 1);
  }
  const std::string mcap = dir.file("run.mcap");
  writeRecording(mcap, run);
  const apfm::Run back = loadRun(mcap);
  ASSERT_EQ(back.frames.size(), run.frames.size());
  for (std::size_t i = 0; i < run.frames.size(); ++i) {
    EXPECT_EQ(back.frames[i].command_v_mps, run.frames[i].command_v_mps) << i;
    EXPECT_EQ(back.frames[i].command_w_rad_s, run.frames[i].command_w_rad_s) << i;
    EXPECT_EQ(back.frames[i].debug, run.frames[i].debug) << i;
    EXPECT_FALSE(back.frames[i].safe_angle_deg) << i;
  }
  // A frame with neither writes no decision message; a bad one is skipped with a warning.
  Frame plain;
  std::string text;
  EXPECT_FALSE(hasDecision(plain));
  encodeDecision(text, run.frames[1], 1'500'000'000ULL);
  Frame decoded;
  EXPECT_EQ(decodeDecision(text, decoded), 1'500'000'000);
  EXPECT_EQ(decoded.debug, run.frames[1].debug);
  EXPECT_THROW(decodeDecision("{\"command\": 1}", decoded), CdrError);
  EXPECT_THROW(decodeDecision("not json", decoded), CdrError);
}

}  // namespace
}  // namespace apfm::bag
