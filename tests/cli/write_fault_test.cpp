// The checked-write path under a failing disk: an LD_PRELOAD shim (write_fault_shim.cpp) makes
// write() or fsync() fail for the files of one folder. Every command that writes must then exit
// 2 with one line naming the file and the OS error, leave the old file as it was and leave no
// temporary behind.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;

struct Outcome {
  int exit_code;
  std::string err;
};

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

/// The CLI, or with the marker "--plotter-is-the-program " in front, the plotter.
std::string program(const std::string& args) {
  const std::string marker = "--plotter-is-the-program ";
  if (args.rfind(marker, 0) == 0) {
#ifdef APFM_PLOTTER
    return std::string(APFM_PLOTTER) + " " + args.substr(marker.size());
#endif
  }
  return std::string(APFM_CLI) + " " + args;
}

/// Runs the CLI with the shim; `fault` is the shim's environment ("APFM_FAULT_FSYNC=1", ...).
Outcome runFaulty(const std::string& dir, const std::string& fault, const std::string& args) {
  const std::string err_file =
      testing::TempDir() + "/apfm_fault_err_" + std::to_string(getpid()) + ".txt";
  // Under AddressSanitizer the shim comes before the sanitizer's runtime; that order is harmless
  // here (the shim only forwards), so the runtime's check is turned off for this child.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string asan_options =
      std::string(asan ? asan : "") + (asan && *asan ? ":" : "") + "verify_asan_link_order=0";
  const std::string command = "ASAN_OPTIONS=" + asan_options +
                              " LD_PRELOAD=" APFM_FAULT_SHIM " APFM_FAULT_DIR=" + dir + " " +
                              fault + " " + program(args) + " > /dev/null 2> " + err_file;
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readAll(err_file)};
}

struct WriteCase {
  std::string label;
  std::string args;  // {} is the output file
  bool journal;      // writes a journal beside it first (branch usage's writer and its message)
};

TEST(WriteFault, EveryCommandKeepsTheOldFileWhenTheDiskFails) {
  const std::string dir =
      fs::weakly_canonical(testing::TempDir() + "/fault_" + std::to_string(getpid())).string();
  const std::vector<WriteCase> cases = {
      {"import-world", "import-world " APFM_SAMPLES_DIR "/worlds/obstacle_avoidance.sdf --out {}",
       false},
      {"resolve", "resolve " APFM_SAMPLES_DIR "/paper_node/paper_node_small.json --out {}", false},
      {"simulate", "simulate --room " APFM_SAMPLES_DIR "/rooms/paper_room.json --out {}", true},
      {"evaluate", "evaluate --generate 2 --jobs 1 --out {}", false},
  };
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"APFM_FAULT_WRITE_BYTES=100", "No space left on device"},
      {"APFM_FAULT_FSYNC=1", "Input/output error"},
  };
  for (const auto& [fault, os_error] : faults) {
    for (const WriteCase& c : cases) {
      // A full disk stops a journalled run at its journal's first line, before the output.
      if (c.journal && fault.find("WRITE") != std::string::npos) continue;
      fs::remove_all(dir);
      fs::create_directories(dir);
      const std::string out = dir + "/out.json";
      std::ofstream(out) << "the old file";
      std::string args = c.args;
      args.replace(args.find("{}"), 2, out);
      const Outcome o = runFaulty(dir, fault, args);
      const std::string label = c.label + " / " + fault + ": " + o.err;
      EXPECT_EQ(o.exit_code, 2) << label;
      // Warnings and progress may come first; the error is the last line, naming file and cause.
      const std::size_t from = o.err.rfind('\n', o.err.size() >= 2 ? o.err.size() - 2 : 0);
      const std::string last = o.err.substr(from == std::string::npos ? 0 : from + 1);
      EXPECT_THAT(last, HasSubstr("apfm: " + out + ": ")) << label;
      EXPECT_THAT(last, HasSubstr(os_error)) << label;
      EXPECT_EQ(readAll(out), "the old file") << label;
      for (const auto& entry : fs::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
            << label << ": " << entry.path();
      }
    }
  }
  fs::remove_all(dir);
}

TEST(WriteFault, WithoutAFaultTheSameCommandsWrite) {
  // The shim itself changes nothing until told: the control for the test above.
  const std::string dir =
      fs::weakly_canonical(testing::TempDir() + "/fault_ok_" + std::to_string(getpid())).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string out = dir + "/room.json";
  const Outcome o = runFaulty(
      dir, "", "import-world " APFM_SAMPLES_DIR "/worlds/obstacle_avoidance.sdf --out " + out);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(readAll(out), HasSubstr("obstacles"));
  fs::remove_all(dir);
}

TEST(StaleTemporaries, ADeadWritersTemporaryIsRemovedByTheNextWrite) {
  const std::string dir = testing::TempDir() + "/stale_" + std::to_string(getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  // A writer killed mid-write leaves ".<name>.tmp-<pid>-XXXXXX". A pid that is surely gone:
  // a child that has exited and been reaped.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  waitpid(dead, nullptr, 0);
  const std::string stale = dir + "/.run.json.tmp-" + std::to_string(dead) + "-abcdef";
  const std::string alive = dir + "/.run.json.tmp-" + std::to_string(getpid()) + "-ghijkl";
  const std::string other = dir + "/.run.json.tmp-notours";
  for (const std::string& f : {stale, alive, other}) std::ofstream(f) << "partial";
  const std::string out = dir + "/room.json";
  const Outcome o = runFaulty(
      dir, "", "import-world " APFM_SAMPLES_DIR "/worlds/obstacle_avoidance.sdf --out " + out);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(alive));  // its owner (this test) lives
  EXPECT_TRUE(fs::exists(other));  // not of our naming
  fs::remove_all(dir);
}

#ifdef APFM_PLOTTER
// The plotter's one-shot writers: figures (--export, each format) and reports (--report, PDF and
// HTML with its PNGs). Each must fail as the CLI does, before anything replaces an old file.
TEST(WriteFault, ThePlottersExportsAndReportsKeepTheOldFiles) {
  if (!fs::exists(APFM_PLOTTER)) GTEST_SKIP() << "the plotter is not built";
  const std::string dir =
      fs::weakly_canonical(testing::TempDir() + "/fault_plotter_" + std::to_string(getpid()))
          .string();
  const std::string input = APFM_SAMPLES_DIR "/paper_node/paper_node_small.json";
  struct PlotterCase {
    std::string args;
    std::string old_file;  // a file the run would replace
  };
  const std::vector<PlotterCase> cases = {
      {"--export " + dir + " --frames 0 --panels forces --format svg", "frame_0000_forces.svg"},
      {"--export " + dir + " --frames 0 --panels forces --format png", "frame_0000_forces.png"},
      {"--export " + dir + " --frames 0 --panels forces --format pdf", "frame_0000_forces.pdf"},
      {"--report " + dir + "/report.pdf --frames 0", "report.pdf"},
      {"--report " + dir + "/report.html --frames 0", "report.html"},
  };
  for (const std::string fault : {"APFM_FAULT_WRITE_BYTES=4000", "APFM_FAULT_FSYNC=1"}) {
    for (const PlotterCase& c : cases) {
      fs::remove_all(dir);
      fs::create_directories(dir);
      const std::string old_file = dir + "/" + c.old_file;
      std::ofstream(old_file) << "the old file";
      const Outcome o = runFaulty(dir, "QT_QPA_PLATFORM=offscreen " + fault,
                                  "--plotter-is-the-program " + c.args + " " + input);
      const std::string label = c.args + " / " + fault + ": " + o.err;
      EXPECT_EQ(o.exit_code, 2) << label;
      EXPECT_THAT(o.err, HasSubstr("apfm-plotter: " + dir)) << label;
      EXPECT_EQ(readAll(old_file), "the old file") << label;
      for (const auto& entry : fs::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos)
            << label << ": " << entry.path();
      }
    }
  }
  fs::remove_all(dir);
}
#endif

}  // namespace
