#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using testing::HasSubstr;

struct Outcome {
  int exit_code;
  std::string err;
};

Outcome run(const std::string& args) {
  const std::string err_file =
      testing::TempDir() + "/apfm_bad_input_err_" + std::to_string(getpid()) + ".txt";
  const int status =
      std::system((std::string(APFM_CLI) + " " + args + " > /dev/null 2> " + err_file).c_str());
  std::ifstream in(err_file);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          std::string((std::istreambuf_iterator<char>(in)), {})};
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
  };
  for (const Reader& r : readers()) {
    for (const auto& [label, text, what] : classes) {
      expectClearError(r, write(r.name + "_bad.json", text), what, label);
    }
    // The valid document passes, and with a UTF-8 byte-order mark too.
    EXPECT_EQ(run(command(r, write(r.name + "_ok.json", r.valid))).exit_code, 0) << r.name;
    EXPECT_EQ(run(command(r, write(r.name + "_bom.json", "\xEF\xBB\xBF" + r.valid))).exit_code, 0)
        << r.name;
    expectClearError(r, testing::TempDir(), "folder", "a folder");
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

}  // namespace
