#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <vector>

#include "cli_runner.h"

namespace {

using testing::HasSubstr;

struct Outcome {
  int exit_code;
  std::string err;
};

Outcome run(const std::string& args) {
  const apfm::test::CliResult r = apfm::test::runApfm(args);
  return {r.exit_code, r.err};
}

std::string lastLine(const std::string& text) {
  const std::size_t end = text.empty() || text.back() != '\n' ? text.size() : text.size() - 1;
  const std::size_t start = text.rfind('\n', end == 0 ? 0 : end - 1);
  return text.substr(start == std::string::npos ? 0 : start + 1,
                     end - (start == std::string::npos ? 0 : start + 1));
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Each reader, the subcommand that feeds a file to it, and a valid document to spoil.
struct Reader {
  std::string name;
  std::string command;  // with {} where the file goes
  std::string valid;
};

const std::vector<Reader>& readers() {
  static const std::vector<Reader> list = {
      {"scan", "fields --scan {}",
       R"({"angle_min_deg": -179, "angle_increment_deg": 1, "ranges": [1.0, 2.0, null]})"},
      {"params", "fields --scan " APFM_SAMPLES_DIR "/scans/two_obstacles.json --params {}",
       R"({"threshold": 0.8})"},
      {"forces", "inspect {}",
       R"({"forces": [{"repulsive": [{"angle": 0, "magnitude": 1}], "attractive": [], "total": []}]})"},
      {"room", "scan --pose 0,0,0 --room {}",
       R"({"room": {"width": 4, "height": 4}, "start": {"x": 0, "y": 0}, "obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radius": 0.2}]})"},
  };
  return list;
}

std::string command(const Reader& r, const std::string& file) {
  std::string c = r.command;
  return c.replace(c.find("{}"), 2, file);
}

void expectClearError(const Reader& r, const std::string& file, const std::string& what,
                      const std::string& label) {
  const Outcome o = run(command(r, file));
  EXPECT_EQ(o.exit_code, 2) << r.name << " / " << label << ": " << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1)
      << r.name << " / " << label << ": " << o.err;
  EXPECT_THAT(o.err, HasSubstr(file)) << r.name << " / " << label;
  EXPECT_THAT(o.err, HasSubstr(what)) << r.name << " / " << label;
}

TEST(BadInput, EveryClassForEveryReader) {
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const std::vector<std::tuple<std::string, std::string, std::string>> classes = {
      {"empty", "", "empty"},
      {"truncated", "{\"a\": [1, 2", "line 1, column"},
      {"binary garbage", std::string("\x00\x01\xfe\xff\x80garbage", 12), "line 1, column 1"},
      {"non-UTF-8", "{\"a\": \"caf\xe9\"}", "line 1, column"},
      {"wrong top-level type", "[1, 2, 3]", "expected an object"},
      {"NaN token", "{\"a\": NaN}", "line 1, column 7"},
      {"Infinity token", "{\"a\": Infinity}", "line 1, column 7"},
      {"out of double range", "{\"a\": 1e400}", "number out of range"},
      {"nested 200000 deep", deep, "nested deeper"},
      {"duplicate keys", "{\"a\": 1, \"a\": 2}", "duplicate key 'a'"},
      // A key's NUL, newline and ANSI escape are written escaped: the line is neither cut nor
      // split, and nothing reaches the terminal raw.
      {"control bytes in a key", "{\"a\\u0000b\\n\\u001b[31m\": 1, \"a\\u0000b\\n\\u001b[31m\": 2}",
       "duplicate key 'a\\u0000b\\n\\u001b[31m'"},
  };
  for (const Reader& r : readers()) {
    for (const auto& [label, text, what] : classes) {
      expectClearError(r, write(r.name + "_bad.json", text), what, label);
    }
    // A valid document followed by NUL bytes is not a valid file.
    expectClearError(r, write(r.name + "_nul.json", r.valid + std::string(4, '\0')), "NUL byte",
                     "trailing NUL bytes");
    // A number of a million digits: refused with an excerpt of it, not a megabyte line.
    const Outcome huge = run(
        command(r, write(r.name + "_huge.json", "{\"a\": 1" + std::string(1000000, '0') + "}")));
    EXPECT_EQ(huge.exit_code, 2) << r.name;
    EXPECT_LT(huge.err.size(), 400u) << r.name;
    EXPECT_THAT(huge.err, HasSubstr("bytes)")) << r.name << ": " << huge.err;
    // Not a regular file: /dev/zero has no size to check first; it is read up to the cap.
    expectClearError(r, "/dev/zero", "too large (more than", "/dev/zero");
    // The valid document passes, and with a UTF-8 byte-order mark too.
    EXPECT_EQ(run(command(r, write(r.name + "_ok.json", r.valid))).exit_code, 0) << r.name;
    EXPECT_EQ(run(command(r, write(r.name + "_bom.json", "\xEF\xBB\xBF" + r.valid))).exit_code, 0)
        << r.name;
    // An empty folder: the shared temporary folder may hold other tests' bags.
    const std::string folder = testing::TempDir() + "/apfm_empty_folder_" + r.name;
    std::filesystem::create_directories(folder);
    expectClearError(r, folder, "folder", "a folder");
    EXPECT_EQ(huge.err.find('\x1b'), std::string::npos);
    expectClearError(r, testing::TempDir() + "/does_not_exist.json", "no such file", "missing");
  }
}

TEST(BadInput, MissingKeysWrongTypesAndBadValuesNameThePlace) {
  const auto& scan = readers()[0];
  const auto& params = readers()[1];
  const auto& forces = readers()[2];
  const auto& room = readers()[3];
  expectClearError(scan, write("s1.json", R"({"angle_increment_deg": 1, "ranges": [1]})"),
                   "missing key 'angle_min_deg'", "missing key");
  expectClearError(
      scan,
      write("s2.json", R"({"angle_min_deg": "-179", "angle_increment_deg": 1, "ranges": [1]})"),
      "angle_min_deg: expected a number, found a string", "string for number");
  expectClearError(
      scan, write("s3.json", R"({"angle_min_deg": 0, "angle_increment_deg": 0, "ranges": [1]})"),
      "angle_increment_deg", "zero increment");
  expectClearError(params, write("p1.json", R"({"robot_width": -0.2})"), "robot_width",
                   "negative size");
  expectClearError(params, write("p2.json", R"({"threshold": "1"})"),
                   "threshold: expected a number", "string for number");
  expectClearError(
      forces,
      write("f1.json",
            R"({"forces": [{"repulsive": [], "attractive": [], "total": [{"angle": 1}]}]})"),
      "forces[0].total[0]: missing key 'magnitude'", "missing key");
  expectClearError(
      forces,
      write(
          "f2.json",
          R"({"forces": [{"repulsive": [], "attractive": [], "total": [{"angle": 1, "magnitude": "2"}]}]})"),
      "forces[0].total[0].magnitude: expected a number, found a string", "string for number");
  expectClearError(
      room,
      write(
          "r1.json",
          R"({"start": {"x": 0, "y": 0}, "obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radius": -1}]})"),
      "obstacles[0].radius", "negative size");
  expectClearError(
      room,
      write(
          "r2.json",
          R"({"start": {"x": 1, "y": 1}, "obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radius": 0.5}]})"),
      "start", "start inside an obstacle");
  expectClearError(
      room,
      write(
          "r3.json",
          R"({"start": {"x": 0, "y": 0}, "obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radious": 0.5}]})"),
      "radious", "unknown key");
  expectClearError(
      room,
      write("r4.json",
            R"({"room": {"width": 0, "height": 3}, "start": {"x": 0, "y": 0}, "obstacles": []})"),
      "room.width", "zero size");
}

TEST(BadInput, HugeArraysAreReadOrRefusedCleanly) {
  // Three hundred thousand beams: a legitimate if odd scan, read and solved without trouble.
  std::string ranges;
  ranges.reserve(300000 * 4);
  for (int i = 0; i < 300000; ++i) ranges += i ? ",2.5" : "2.5";
  const std::string f = write(
      "huge_scan.json",
      R"({"angle_min_deg": -180, "angle_increment_deg": 0.0012, "ranges": [)" + ranges + "]}");
  EXPECT_EQ(run("fields --scan " + f).exit_code, 0);
}

TEST(BadInput, ExtremeButFiniteValuesAreRefusedWithTheirLimit) {
  const auto& scan = readers()[0];
  const auto& params = readers()[1];
  const auto& room = readers()[3];
  // Once a SIGSEGV (1 / increment infinite) and a hang (a += 1.0 loop past 2^53).
  expectClearError(
      scan,
      write("x1.json",
            R"({"angle_min_deg": 0, "angle_increment_deg": 1e-308, "ranges": [0.5, 1]})"),
      "angle_increment_deg must be from 1e-06 to 360", "increment 1e-308");
  expectClearError(
      scan,
      write("x2.json", R"({"angle_min_deg": 1e20, "angle_increment_deg": 1, "ranges": [0.5]})"),
      "angle_min_deg must be within +-1e+06", "angle_min 1e20");
  expectClearError(params, write("x3.json", R"({"gamma": 1e308})"), "'gamma' must be at most 1e+06",
                   "gamma 1e308");
  expectClearError(params, write("x4.json", R"({"range_max": 1e308})"),
                   "'range_max' must be at most 1e+06", "range_max 1e308");
  expectClearError(params, write("x5.json", R"({"lidar_increment_deg": 1e-310})"),
                   "lidar_increment_deg", "lidar increment 1e-310");
  // Once a hang in the bounce times of a cylinder this fast.
  expectClearError(
      room,
      write(
          "x6.json",
          R"({"room": {"width": 4, "height": 4}, "start": {"x": 0, "y": 0}, "obstacles": [{"type": "cylinder", "x": 1, "y": 1, "radius": 0.2, "vx": 1e17}]})"),
      "obstacles[0].vx: a moving cylinder is at most 1000", "vx 1e17");
  // The options are the same parameters.
  for (const std::string option : {"--gamma 1e308", "--range-max 1e308"}) {
    const Outcome o = run("fields --scan " APFM_SAMPLES_DIR "/scans/two_obstacles.json " + option);
    EXPECT_EQ(o.exit_code, 2) << option;
    EXPECT_THAT(o.err, HasSubstr("must be at most 1e+06")) << option;
  }
  // simulate refuses the LiDAR before it starts: no journal is left behind.
  const std::string out = testing::TempDir() + "/" + std::to_string(getpid()) + "_x7_run.json";
  const Outcome sim = run("simulate --room " APFM_SAMPLES_DIR "/rooms/paper_room.json --params " +
                          write("x7.json", R"({"lidar_increment_deg": 1e-310})") + " --out " + out);
  EXPECT_EQ(sim.exit_code, 2) << sim.err;
  EXPECT_THAT(sim.err, HasSubstr("lidar_increment_deg"));
  EXPECT_FALSE(std::filesystem::exists(out + ".journal"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(BadInput, WorldsAreBoundedAndDegenerateShapesSaidSo) {
  // libsdformat's memory grows faster than linearly in the models: refused before it starts.
  std::string models;
  for (int i = 0; i < 1001; ++i) models += "<model name=\"m" + std::to_string(i) + "\"/>";
  const std::string many =
      write("many.sdf", "<sdf version=\"1.6\"><world name=\"w\">" + models + "</world></sdf>");
  const Outcome refused = run("import-world " + many + " --out " + many + ".json");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_THAT(refused.err, HasSubstr(many + ": a world has at most 1000 models and includes"));
  // A box of size 0 is no obstacle, and the user is told.
  const std::string zero = write(
      "zero.sdf",
      R"(<sdf version="1.6"><world name="w"><model name="z"><pose>1 1 0.1 0 0 0</pose><link name="l"><collision name="c"><geometry><box><size>0 1 1</size></box></geometry></collision></link></model></world></sdf>)");
  const Outcome warned = run("import-world " + zero + " --out " + zero + ".json");
  EXPECT_EQ(warned.exit_code, 0) << warned.err;
  EXPECT_THAT(warned.err, HasSubstr("model 'z': box collision 'c' has a size or scale <= 0"));
  // /dev/zero as a world: read with the cap, not by libsdformat forever.
  const Outcome endless = run("import-world /dev/zero --out " + zero + ".json");
  EXPECT_EQ(endless.exit_code, 2);
  EXPECT_THAT(endless.err, HasSubstr("/dev/zero: the file is too large (more than 64 MiB)"));
}

TEST(BadInput, MergeAndRecoverRefuseWhatNoRunWrites) {
  const std::string header =
      "room,difficulty,method,status,steps,path_length_m,path_efficiency,min_clearance_m,"
      "mean_clearance_m,heading_oscillation_deg,mean_compute_us,max_compute_us\n";
  const std::vector<std::tuple<std::string, std::string, std::string>> shards = {
      {"nan cell", "r1,easy,laplace,reached,10,nan,1,0.5,0.6,1,2,3\n",
       "line 2: column path_length_m: 'nan' is not a finite number"},
      {"inf cell", "r1,easy,laplace,reached,10,1,1,0.5,0.6,inf,2,3\n",
       "column heading_oscillation_deg: 'inf' is not a finite number"},
      {"NUL byte", std::string("r1,easy,laplace,reached,10,1,1,0.5,0.6,1,2,3\n\0", 46),
       "line 3: a NUL byte"},
  };
  for (const auto& [label, rows, what] : shards) {
    const std::string f = write("shard.csv", header + rows);
    const Outcome o = run("evaluate merge " + f);
    EXPECT_EQ(o.exit_code, 2) << label << ": " << o.err;
    EXPECT_THAT(o.err, HasSubstr(f + ": line ")) << label;
    EXPECT_THAT(o.err, HasSubstr(what)) << label << ": " << o.err;
  }
  // An empty room's clearance is inf: that one is what a run writes.
  EXPECT_EQ(run("evaluate merge " +
                write("inf.csv", header + "r1,easy,laplace,reached,10,1,1,inf,inf,1,2,3\n"))
                .exit_code,
            0);
  const std::string frame =
      R"({"forces": {"repulsive": [{"angle": 0, "magnitude": 1}], "attractive": [], "total": []}, "frame": 0, "lidar": null})";
  const std::vector<std::pair<std::string, std::string>> journals = {
      {R"({"format": "apfm-journal", "version": 1, "version": 1})", "duplicate key 'version'"},
      {R"({"format": "apfm-journal", "version": 2})", "journal version '2'"},
      {R"({"format": "apfm-journal", "version": 1, "room": {"start": {"x": 0, "y": 0}, "obstacles": [{"type": "cylinder", "x": 0, "y": 0, "radius": 1}]}})",
       "room.start: inside obstacles[0]"},
  };
  for (const auto& [first_line, what] : journals) {
    const std::string j = write("bad.journal", first_line + "\n" + frame + "\n");
    const Outcome o = run("recover " + j + " --out " + j + ".json");
    EXPECT_EQ(o.exit_code, 2) << what << ": " << o.err;
    EXPECT_THAT(o.err, HasSubstr(j + ": line 1")) << o.err;
    EXPECT_THAT(o.err, HasSubstr(what)) << o.err;
  }
}

TEST(BadInput, ARoomOfAHundredThousandObstaclesLoads) {
  // Loading was quadratic (each obstacle rebuilt the whole list): 100k obstacles took 98 s.
  std::string obstacles;
  for (int i = 0; i < 100000; ++i) {
    obstacles += (i ? "," : "") + std::string(R"({"type": "cylinder", "x": )") +
                 std::to_string(2 + (i % 300) * 0.1) + R"(, "y": )" +
                 std::to_string(2 + (i / 300) * 0.1) + R"(, "radius": 0.01})";
  }
  const std::string f =
      write("many.json", R"({"start": {"x": 0, "y": 0}, "obstacles": [)" + obstacles + "]}");
  const Outcome o = run("scan --pose 0,0,0 --room " + f);
  EXPECT_EQ(o.exit_code, 0) << o.err;
}

// The one output guard: no command writes over a file it read, whether the output names it,
// links to it or is a hard link of it. The input stays as it was and the line names both.
TEST(OutputGuard, NoCommandWritesOverItsInput) {
  namespace fs = std::filesystem;
  const std::string dir = testing::TempDir() + "/guard_" + std::to_string(getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto copy = [&](const std::string& from, const std::string& name) {
    const std::string to = dir + "/" + name;
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
    return to;
  };
  const std::string world = copy(APFM_SAMPLES_DIR "/worlds/obstacle_avoidance.sdf", "w.sdf");
  const std::string room = copy(APFM_SAMPLES_DIR "/rooms/paper_room.json", "room.json");
  const std::string node = copy(APFM_SAMPLES_DIR "/paper_node/paper_node_small.json", "node.json");
  const std::string journal = dir + "/run.json.journal";
  std::ofstream(journal)
      << R"({"format": "apfm-journal", "version": 1})" << '\n'
      << R"({"forces": {"repulsive": [{"angle": 0, "magnitude": 1}], "attractive": [], "total": []}, "frame": 0, "lidar": null})"
      << '\n';
  const std::string results = dir + "/results.csv";
  std::ofstream(results)
      << "room,difficulty,method,status,steps,path_length_m,path_efficiency,min_clearance_m,"
         "mean_clearance_m,heading_oscillation_deg,mean_compute_us,max_compute_us\n"
         "r1,easy,laplace,reached,10,1,1,0.5,0.6,1,2,3\n";
  const std::string journal_json = dir + "/journal_named.json";
  fs::copy_file(journal, journal_json);
  fs::create_symlink(room, dir + "/link_to_room.json");
  fs::create_hard_link(node, dir + "/hard_link_of_node.json");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"import-world " + world + " --out " + world, world},
      {"simulate --room " + room + " --out " + room, room},
      {"simulate --room " + room + " --out " + dir + "/link_to_room.json", room},
      {"resolve " + node + " --out " + node, node},
      {"resolve " + node + " --out " + dir + "/hard_link_of_node.json", node},
      // A journal named like a recording: the output's extension alone would refuse the other.
      {"recover " + journal_json + " --out " + journal_json, journal_json},
      {"evaluate merge " + results + " --out " + results, results},
      {"evaluate merge " + results + " --summary " + results, results},
  };
  for (const auto& [args, input] : cases) {
    std::ifstream before_in(input, std::ios::binary);
    const std::string before((std::istreambuf_iterator<char>(before_in)), {});
    const Outcome o = run(args);
    EXPECT_EQ(o.exit_code, 2) << args << ": " << o.err;
    EXPECT_THAT(o.err, HasSubstr("refusing to overwrite")) << args << ": " << o.err;
    // Warnings may come first (a world's skipped plane); the error is one line, the last.
    EXPECT_EQ(lastLine(o.err).rfind("apfm: ", 0), 0u) << args << ": " << o.err;
    std::ifstream after_in(input, std::ios::binary);
    const std::string after((std::istreambuf_iterator<char>(after_in)), {});
    EXPECT_EQ(after, before) << args;
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  fs::remove_all(dir);
}

}  // namespace
