// readForcesFile reads bulk files with simdjson and falls back to the DOM reader for anything it
// cannot vouch for. These tests hold it to the DOM reader (runFromJson on readJsonFile): the same
// Run, the same warnings, or the same error message, on valid files of every shape and on
// thousands of mutated ones.
#include "apfm/fast_forces_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "apfm/error.h"
#include "apfm/forces_file.h"
#include "apfm/json_file.h"

namespace apfm {
namespace {

namespace fs = std::filesystem;

class FastForcesReader : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("apfm_fast_reader_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text, const std::string& name = "f.json") {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  fs::path dir_;
};

struct Outcome {
  std::optional<Run> run;
  std::string error;
};

Outcome viaDom(const std::string& path) {
  try {
    return {runFromJson(readJsonFile(path), path), ""};
  } catch (const Error& e) {
    return {std::nullopt, e.what()};
  }
}

Outcome viaReader(const std::string& path) {
  try {
    return {readForcesFile(path), ""};
  } catch (const Error& e) {
    return {std::nullopt, e.what()};
  }
}

bool sameDouble(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

bool sameOptional(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || sameDouble(*a, *b));
}

bool sameSeries(const FieldSeries& a, const FieldSeries& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!sameDouble(a[i].angle_deg, b[i].angle_deg) || !sameDouble(a[i].magnitude, b[i].magnitude))
      return false;
  }
  return true;
}

std::string differenceOf(const Run& a, const Run& b) {
  if (a.warnings != b.warnings) return "warnings";
  if (a.frames.size() != b.frames.size()) return "frame count";
  for (std::size_t i = 0; i < a.frames.size(); ++i) {
    const Frame& x = a.frames[i];
    const Frame& y = b.frames[i];
    const std::string at = "frame " + std::to_string(i) + ": ";
    if (!sameSeries(x.repulsive, y.repulsive) || !sameSeries(x.attractive, y.attractive) ||
        !sameSeries(x.total, y.total))
      return at + "fields";
    if (!sameOptional(x.time_s, y.time_s) || !sameOptional(x.safe_angle_deg, y.safe_angle_deg))
      return at + "time or safe angle";
    if (x.pose_world != y.pose_world) return at + "pose";
    if (x.obstacles.has_value() != y.obstacles.has_value()) return at + "obstacles";
    if (x.obstacles) {
      if (x.obstacles->size() != y.obstacles->size()) return at + "obstacle count";
      for (std::size_t k = 0; k < x.obstacles->size(); ++k) {
        const Obstacle& p = (*x.obstacles)[k];
        const Obstacle& q = (*y.obstacles)[k];
        if (p.center_rad != q.center_rad || p.width_rad != q.width_rad ||
            p.distance_m != q.distance_m || p.sigma_rad != q.sigma_rad ||
            p.amplitude != q.amplitude || p.first_beam != q.first_beam || p.count != q.count)
          return at + "obstacle";
      }
    }
    if (x.scan.has_value() != y.scan.has_value()) return at + "scan presence";
    if (x.scan) {
      if (!sameDouble(x.scan->angle_min_rad, y.scan->angle_min_rad) ||
          !sameDouble(x.scan->increment_rad, y.scan->increment_rad) ||
          !sameOptional(x.scan->range_max_m, y.scan->range_max_m) ||
          x.scan->ranges_m.size() != y.scan->ranges_m.size())
        return at + "scan geometry";
      for (std::size_t k = 0; k < x.scan->ranges_m.size(); ++k) {
        if (!sameDouble(x.scan->ranges_m[k], y.scan->ranges_m[k])) return at + "scan ranges";
      }
    }
  }
  if (a.meta.has_value() != b.meta.has_value()) return "meta presence";
  if (a.meta) {
    const RecordingMeta& m = *a.meta;
    const RecordingMeta& n = *b.meta;
    if (m.format != n.format || m.version != n.version || m.parameters != n.parameters ||
        m.room != n.room || m.status != n.status || m.final_pose != n.final_pose)
      return "meta";
  }
  return "";
}

void expectSameOutcome(const std::string& path, const std::string& what) {
  const Outcome dom = viaDom(path);
  const Outcome fast = viaReader(path);
  ASSERT_EQ(fast.error, dom.error) << what;
  ASSERT_EQ(fast.run.has_value(), dom.run.has_value()) << what;
  if (dom.run) {
    EXPECT_EQ(differenceOf(*fast.run, *dom.run), "") << what;
  }
}

// A recording with every optional key, as this project writes it.
Run sampleRecording() {
  Run run;
  RecordingMeta meta;
  meta.parameters = Parameters{};
  meta.room = nlohmann::json{{"room", {{"width", 7.4}, {"height", 7.4}}}};
  meta.status = "reached";
  meta.final_pose = Pose2D{1.5, -0.25, 0.3};
  run.meta = meta;
  for (int k = 0; k < 3; ++k) {
    Frame f;
    for (int a = -179; a <= 180; a += 60) {
      f.repulsive.push_back({static_cast<double>(a), 0.1 * k + a * 1e-3});
      f.attractive.push_back({static_cast<double>(a), 6.36 * std::abs(a) / 57.3});
      f.total.push_back({static_cast<double>(a), 1.0 / 3.0 + k});
    }
    f.time_s = k * 1.4;
    f.pose_world = Pose2D{0.1 * k, 0.0, -0.5};
    f.safe_angle_deg = -14.0 + k;
    Obstacle o;
    o.center_rad = 0.5;
    o.width_rad = 0.2;
    o.distance_m = 0.6;
    o.sigma_rad = 0.3;
    o.amplitude = 21.9;
    o.first_beam = 170;
    o.count = 12;
    f.obstacles = std::vector<Obstacle>{o};
    Scan s;
    s.angle_min_rad = -179.0 * 3.141592653589793 / 180.0;
    s.increment_rad = 60.0 * 3.141592653589793 / 180.0;
    s.ranges_m = {2.31, 0.5, NAN, 6.0, 1.25, 0.75};
    f.scan = s;
    run.frames.push_back(f);
  }
  return run;
}

TEST_F(FastForcesReader, ReadsARecordingAsTheDomReaderDoes) {
  const std::string path = (dir_ / "rec.json").string();
  writeForcesFile(path, sampleRecording());
  expectSameOutcome(path, "recording");
  EXPECT_EQ(viaReader(path).run->frames.size(), 3u);
  EXPECT_TRUE(readForcesFileFast(path, {}, nullptr).has_value()) << "the fast path declined";
}

TEST_F(FastForcesReader, ReadsThePapersNodeFormatAndItsVariants) {
  const std::string frame =
      R"({"repulsive": [{"angle": -179, "magnitude": 0.0}, {"angle": 180, "magnitude": 1e-3}],
          "attractive": [{"magnitude": 19.87, "angle": -179}],
          "total": [{"angle": 0, "magnitude": -0}, {"angle": 359, "magnitude": -0.0},
                    {"angle": 1, "magnitude": 12345678901234567890123},
                    {"angle": 2, "magnitude": 2.5E+2}]})";
  const std::string lidar =
      R"({"samples": [{"angle": -179, "distance": 2.31}, {"angle": -178, "distance": null},
                      {"angle": -177, "distance": 6.0}]})";
  const std::string uneven =
      R"({"samples": [{"angle": 0, "distance": 1}, {"angle": 5, "distance": 1},
                      {"angle": 6, "distance": 1}]})";
  const std::vector<std::pair<std::string, std::string>> files = {
      {"plain",
       "{\"forces\": [" + frame + "," + frame + "], \"lidar\": [" + lidar + "," + lidar + "]}"},
      {"bom", "\xEF\xBB\xBF{\"forces\": [" + frame + "]}"},
      {"lidar null", "{\"lidar\": null, \"forces\": [" + frame + "]}"},
      {"lidar first", "{\"lidar\": [" + lidar + "], \"forces\": [" + frame + "]}"},
      {"lidar short", "{\"forces\": [" + frame + "," + frame + "], \"lidar\": [" + lidar + "]}"},
      {"lidar long", "{\"forces\": [" + frame + "], \"lidar\": [" + lidar + "," + lidar + "]}"},
      {"lidar uneven", "{\"forces\": [" + frame + "], \"lidar\": [" + uneven + "]}"},
      {"lidar empty", "{\"forces\": [" + frame + "], \"lidar\": [{\"samples\": []}]}"},
      {"no frames", "{\"forces\": []}"},
      {"meta null", "{\"meta\": null, \"forces\": [" + frame + "]}"},
      {"meta newer",
       "{\"meta\": {\"version\": 7, \"parameters\": {\"nonsense\": 1}}, "
       "\"forces\": [" +
           frame + "]}"},
      {"meta after lidar", "{\"forces\": [" + frame + "], \"lidar\": [" + lidar +
                               "], \"meta\": {\"parameters\": {\"range_max\": 3.5}}}"},
      {"compact", "{\"forces\":[{\"repulsive\":[],\"attractive\":[],\"total\":[]}]}"},
      {"unknown key", "{\"forces\": [" + frame + "], \"extra\": {\"a\": [1, 2]}}"},
      {"unknown frame key",
       "{\"forces\": [{\"repulsive\": [], \"attractive\": [], \"total\": [], "
       "\"colour\": \"red\"}]}"},
      {"escaped key",
       "{\"forces\": [{\"repulsive\": [], \"attr\\u0061ctive\": [], "
       "\"total\": []}]}"},
  };
  // Files that the fast path must take itself rather than hand to the DOM reader.
  const std::set<std::string> declined = {"unknown key", "unknown frame key", "escaped key"};
  for (const auto& [name, text] : files) {
    const std::string path = write(text);
    expectSameOutcome(path, name);
    EXPECT_EQ(readForcesFileFast(path, {}, nullptr).has_value(), !declined.count(name)) << name;
  }
}

TEST_F(FastForcesReader, GivesTheDomReadersMessagesOnBadFiles) {
  const std::vector<std::pair<std::string, std::string>> files = {
      {"empty", ""},
      {"blank", "  \n "},
      {"syntax", "{\"forces\": [}"},
      {"trailing", "{\"forces\": []} x"},
      {"two roots", "{\"forces\": []} {}"},
      {"not an object", "[1, 2]"},
      {"no forces", "{\"lidar\": []}"},
      {"missing total", "{\"forces\": [{\"repulsive\": [], \"attractive\": []}]}"},
      {"string angle",
       "{\"forces\": [{\"repulsive\": [{\"angle\": \"1\", \"magnitude\": 2}], "
       "\"attractive\": [], \"total\": []}]}"},
      {"null magnitude",
       "{\"forces\": [{\"repulsive\": [{\"angle\": 1, \"magnitude\": null}], "
       "\"attractive\": [], \"total\": []}]}"},
      {"huge number",
       "{\"forces\": [{\"repulsive\": [{\"angle\": 1, \"magnitude\": 1e400}], "
       "\"attractive\": [], \"total\": []}]}"},
      {"duplicate", "{\"forces\": [], \"forces\": []}"},
      {"duplicate in sample",
       "{\"forces\": [{\"repulsive\": [{\"angle\": 1, \"angle\": 2, "
       "\"magnitude\": 2}], \"attractive\": [], \"total\": []}]}"},
      {"same lidar angles",
       "{\"forces\": [], \"lidar\": [{\"samples\": [{\"angle\": 1, "
       "\"distance\": 1}, {\"angle\": 1, \"distance\": 2}]}]}"},
      {"bad meta", "{\"meta\": {\"parameters\": {\"gamma\": -1}}, \"forces\": []}"},
      {"bad pose",
       "{\"forces\": [{\"repulsive\": [], \"attractive\": [], \"total\": [], "
       "\"pose\": {\"x\": 1}}]}"},
      {"deep",
       "{\"forces\": [], \"extra\": " + std::string(300, '[') + std::string(300, ']') + "}"},
      {"deep in meta", "{\"meta\": {\"room\": " + std::string(254, '[') + std::string(254, ']') +
                           "}, \"forces\": []}"},
      {"bad utf-8", "{\"forces\": [], \"x\": \"\xC3\x28\"}"},
      {"control in key", "{\"forces\": [], \"a\x01\": 1}"},
  };
  for (const auto& [name, text] : files) {
    const std::string path = write(text);
    expectSameOutcome(path, name);
    EXPECT_FALSE(viaReader(path).run && name != "deep in meta") << name << " should fail";
  }
  const Outcome missing = viaReader((dir_ / "none.json").string());
  EXPECT_EQ(missing.error, viaDom((dir_ / "none.json").string()).error);
  EXPECT_EQ(viaReader(dir_.string()).error, viaDom(dir_.string()).error);
}

// Random single-byte edits of a valid recording: every outcome must match the DOM reader's.
TEST_F(FastForcesReader, AgreesWithTheDomReaderOnMutatedFiles) {
  const std::string valid = runToJson(sampleRecording()).dump(1);
  const std::string alphabet = "{}[]\":,.-+eE0123456789 \nnulltruefalse\\ax";
  std::mt19937_64 rng(42);
  for (int t = 0; t < 1500; ++t) {
    std::string text = valid;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0:
          text.erase(at, 1);
          break;
        case 1:
          text.insert(at, 1, c);
          break;
        default:
          text[at] = c;
          break;
      }
    }
    expectSameOutcome(write(text), "mutation " + std::to_string(t));
    if (HasFailure()) {
      ADD_FAILURE() << text;
      return;
    }
  }
}

TEST_F(FastForcesReader, ReportsProgressAndHonoursCancel) {
  const std::string path = (dir_ / "rec.json").string();
  writeForcesFile(path, sampleRecording());
  std::vector<double> seen;
  readForcesFile(path, [&](double f) { seen.push_back(f); });
  ASSERT_GE(seen.size(), 2u);
  EXPECT_EQ(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));

  std::atomic<bool> cancel{true};
  try {
    readForcesFile(path, {}, &cancel);
    FAIL() << "a cancelled read returned";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cancelled");
  }
}

}  // namespace
}  // namespace apfm
