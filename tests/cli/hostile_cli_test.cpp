// The second attack's command lines (issue 29), run as a user would, under a 2 GB address-space
// limit (prlimit; none under ASan) and a watchdog (a hang is killed and fails, no speed is
// asserted): style files that crashed or hung the plotter, evaluate's shard, method list and
// output paths, the files it skipped without a word.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/address_limit.h"
#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing::Not;

/// `timeout` kills a hang; `prlimit` gives the attack's address space.
std::string limits() {
  std::string prefix = "timeout -s KILL 600 ";
  if (apfm::test::kAddressSpaceLimited) {
    prefix += "prlimit --as=" + std::to_string(apfm::test::kAttackAddressSpaceBytes) + " -- ";
  }
  return prefix;
}

class HostileCli : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("hostile_cli_" + std::to_string(::getpid()) + "_" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }
  apfm::test::CliResult apfm(const std::string& args) const {
    return apfm::test::runApfm(args, limits());
  }

  fs::path dir_;
};

#ifdef APFM_PLOTTER
apfm::test::CliResult plotter(const std::string& args) {
  return apfm::test::runCommand("QT_QPA_PLATFORM=offscreen " + limits() + APFM_PLOTTER " " + args);
}
#endif

TEST_F(HostileCli, StyleRangesThatCrashedOrHungThePlotterAreBoundedOrRefused) {
#ifndef APFM_PLOTTER
  GTEST_SKIP() << "the plotter is not built";
#else
  if (!fs::exists(APFM_PLOTTER)) GTEST_SKIP() << "the plotter is not built";
  const std::string run = APFM_SAMPLES_DIR "/runs/paper_room.json";
  const auto exportWith = [&](const std::string& axes) {
    const std::string style = write("style.json", R"({"axes": )" + axes + "}");
    fs::remove_all(path("out"));
    return plotter("--export " + path("out") + " --frames 0 --panels forces,scan --style " + style +
                   " " + run);
  };
  // Refused by the reader, naming the key.
  for (const std::string& axes :
       {std::string(R"({"forces": {"angle": [-1e20, 1e20]}})"),
        std::string(R"({"forces": {"magnitude": [1, 1.0000000000000002]}})"),
        std::string(R"({"scan": {"range": [5, 5.000000000000001]}})"),
        std::string(R"({"scan": {"angle": [-1e300, 0]}})")}) {
    SCOPED_TRACE(axes);
    const auto r = exportWith(axes);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_THAT(r.err, HasSubstr("style.json"));
    EXPECT_THAT(r.err, HasSubstr("axes"));
  }
  // Wide but finite: drawn with a bounded number of ticks.
  for (const std::string& axes :
       {std::string(R"({"forces": {"angle": [-1e6, 1e6]}})"),
        std::string(R"({"scan": {"angle": [-1e9, 1e9], "range": [-1e11, 1e11]}})"),
        std::string(R"({"forces": {"magnitude": [1e11, null]}})"),
        std::string(R"({"scan": {"angle": [179.99999, null]}})")}) {
    SCOPED_TRACE(axes);
    const auto r = exportWith(axes);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
#endif
}

TEST_F(HostileCli, ShardsAreParsedIn64BitsAndQuotedAsGiven) {
  const std::string base = "evaluate --generate 3 --seed 2 --out " + path("r.csv") + " ";
  auto r = apfm(base + "--shard 0/4294967297");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(path("r.csv"));
  std::string header, line;
  std::getline(in, header);
  int rows = 0;
  while (std::getline(in, line)) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(rows, 1);  // one room of three, laplace only
  r = apfm(base + "--shard 4294967297/4294967297");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--shard '4294967297/4294967297': want I/N with 0 <= I < N"));
  r = apfm(base + "--shard 0/18446744073709551616");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("'0/18446744073709551616'"));
  r = apfm(base + "--shard ''");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--shard '': want I/N"));
}

TEST_F(HostileCli, EvaluateRefusesRepeatedMethodsAndCollidingOutputs) {
  const std::string gen = "evaluate --generate 2 ";
  auto r = apfm(gen + "--methods laplace,laplace --out " + path("r.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--methods names laplace twice"));
  r = apfm(gen + "--out " + path("x") + " --summary " + path("x"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--out and --summary are the same file"));
  EXPECT_FALSE(fs::exists(path("x")));
  r = apfm("evaluate merge " + path("a.csv") + " --out " + path("m.csv") + " --summary " +
           path("m.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("the same file"));

  // The rooms folder is no place for the runs, nor for a summary the next evaluate would read.
  ASSERT_EQ(apfm("generate --count 2 --out " + path("rooms")).exit_code, 0);
  r = apfm("evaluate --rooms " + path("rooms") + " --record " + path("rooms") + " --out " +
           path("r.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is the --rooms folder"));
  r = apfm("evaluate --rooms " + path("rooms") + " --out " + path("r.csv") + " --summary " +
           path("rooms/summary.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is in the --rooms folder"));
  r = apfm("evaluate --rooms " + path("rooms") + " --record " + path("runs") + " --out " +
           path("runs/r.csv"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is in the --record folder"));
}

TEST_F(HostileCli, EvaluateSaysWhichFilesItSkips) {
  ASSERT_EQ(apfm("generate --count 1 --out " + path("rooms")).exit_code, 0);
  fs::create_symlink(path("nowhere.world"), path("rooms/dangling.world"));
  fs::create_symlink("/dev/zero", path("rooms/zero.json"));
  ASSERT_EQ(::mkfifo(path("rooms/pipe.world").c_str(), 0600), 0);
  const auto r = apfm("evaluate --rooms " + path("rooms") + " --out " + path("r.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"dangling.world", "zero.json", "pipe.world"}) {
    EXPECT_THAT(r.err, HasSubstr(std::string(name) + ": skipped: not a regular file")) << name;
  }
}

TEST_F(HostileCli, ErrorLinesAreShort) {
  // A path of 5,000 characters: the line names its start and how much more there was.
  std::string deep;
  for (int i = 0; i < 500; ++i) deep += "abcdefghi/";
  const auto r = apfm("inspect " + path(deep + "x.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LE(r.err.size(), 400u) << r.err.substr(0, 400);
  EXPECT_THAT(r.err, HasSubstr("apfm: " + path("abcdefghi/")));
  EXPECT_THAT(r.err, HasSubstr("more characters)"));
}

}  // namespace

namespace {

/// Runs `program` (a shell command ending in a FIFO's path) in the background, waits until it
/// says it waits for that FIFO (and fails the script if it never does: 60 s of polls), then
/// writes `feed` (a file) into the FIFO and waits for the program: its stdout, stderr and exit.
apfm::test::CliResult feedFifo(const fs::path& dir, const std::string& program,
                               const std::string& feed) {
  const std::string fifo = (dir / "in.json").string();
  const std::string err = (dir / "err.txt").string();
  const std::string out = (dir / "out.txt").string();
  fs::remove(fifo);
  fs::remove(err);
  fs::remove(out);
  if (::mkfifo(fifo.c_str(), 0600) != 0) return {};
  const std::string script =
      "( " + program + " " + fifo + " > " + out + " 2> " + err +
      " & pid=$!; i=0; until grep -q 'waiting for data on FIFO' " + err +
      "; do i=$((i+1)); if [ $i -gt 1200 ]; then kill $pid; echo 'no notice' >&2; exit 9; fi; "
      "sleep 0.05; done; cat " +
      feed + " > " + fifo + "; wait $pid )";
  apfm::test::CliResult r = apfm::test::runCommand(script);
  std::ifstream o(out), e(err);
  r.out.assign(std::istreambuf_iterator<char>(o), {});
  r.err += std::string(std::istreambuf_iterator<char>(e), {});
  return r;
}

}  // namespace

// A FIFO named on the command line (issue 29): read like `cat` would, after a line on stderr
// that says what the program waits for; a bag, whose readers seek, refused in one line.
TEST_F(HostileCli, AFifoOnTheCommandLineIsWaitedOnSayingSo) {
  const std::string run = APFM_SAMPLES_DIR "/runs/paper_room.json";
  const std::string fifo = path("in.json");
  auto r = feedFifo(dir_, limits() + APFM_CLI " inspect", run);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("apfm: waiting for data on FIFO " + fifo + "\u2026"));
  EXPECT_THAT(r.out, HasSubstr("\"frames\":28"));
  r = feedFifo(dir_, limits() + APFM_CLI " inspect", APFM_SAMPLES_DIR "/bags/cluttered_run.mcap");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(fifo + ": an MCAP bag through a FIFO: a bag is read by seeking"));
#ifdef APFM_PLOTTER
  if (!fs::exists(APFM_PLOTTER)) GTEST_SKIP() << "the plotter is not built";
  r = feedFifo(dir_,
               "QT_QPA_PLATFORM=offscreen " + limits() + APFM_PLOTTER " --export " + path("plots") +
                   " --frames 0 --panels forces",
               run);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("apfm-plotter: waiting for data on FIFO " + fifo + "\u2026"));
  EXPECT_TRUE(fs::exists(path("plots/frame_0000_forces.png"))) << r.out;
#endif
}
