// Journals of real `apfm simulate` runs sharing an output (issue 18): a second run leaves the
// first one's live journal alone, a re-run after a kill keeps the old journal, SIGTERM stops a
// run with its journal whole, and recover refuses a journal that is still being written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_runner.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using apfm::test::completeLines;
using testing::HasSubstr;

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

struct Outcome {
  int exit_code = -1;
  std::string err;
};

Outcome run(const std::string& args) {
  const apfm::test::CliResult r = apfm::test::runApfm(args);
  return {r.exit_code, r.err};
}

// A run is caught in the middle by SIGSTOP as soon as its journal holds a few steps: a step takes
// well under a millisecond now, so any "slow enough" run is a race, and a long one fills the disk
// with its journal. Stopped, the run is alive and owns its journal but writes nothing more.
class SharedOutput : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::TempDir() + "/apfm_journal_" + std::to_string(getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The U trap (never left, with the stuck rule off) keeps the run going until it is stopped;
    // few beams keep its journal small, and max_steps bounds it should the test lose it.
    params_ = dir_ + "/long.json";
    std::ofstream(params_) << R"({"lidar_beams": 90, "lidar_increment_deg": 4, )"
                              R"("lidar_angle_min_deg": -178, "max_steps": 5000, )"
                              R"("end_when_stuck": false})";
    out_ = dir_ + "/run.json";
    journal_ = out_ + ".journal";
  }
  void TearDown() override {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    fs::remove_all(dir_);
  }

  std::string simulateArgs() const {
    return "simulate --room " + std::string(APFM_SAMPLES_DIR) + "/rooms/u_trap.json --params " +
           params_ + " --out " + out_;
  }

  /// Starts a long simulate, waits until its journal holds `lines` lines and pauses it there
  /// (SIGSTOP); resume() lets it go on.
  void startLongRun(std::size_t lines) {
    std::vector<std::string> args = {
        APFM_CLI,   "simulate", "--room", std::string(APFM_SAMPLES_DIR) + "/rooms/u_trap.json",
        "--params", params_,    "--out",  out_};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ASSERT_EQ(posix_spawn(&pid_, APFM_CLI, nullptr, nullptr, argv.data(), environ), 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (completeLines(journal_) < lines && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill(pid_, SIGSTOP);
    ASSERT_GE(completeLines(journal_), lines);
    // Still running when paused: its journal has no final line, and it exited with no status.
    int status = 0;
    ASSERT_EQ(waitpid(pid_, &status, WUNTRACED), pid_);
    ASSERT_TRUE(WIFSTOPPED(status)) << "the run ended before it was caught";
  }

  void resume() { kill(pid_, SIGCONT); }

  /// Sends `sig` to the paused run, lets it take it, and returns the wait status.
  int stop(int sig) {
    kill(pid_, sig);
    resume();
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = 0;
    return status;
  }

  std::string dir_, params_, out_, journal_;
  pid_t pid_ = 0;
};

TEST_F(SharedOutput, ASecondRunLeavesTheLiveJournalAlone) {
  startLongRun(3);
  const Outcome second = run(simulateArgs());
  EXPECT_EQ(second.exit_code, 2);
  EXPECT_THAT(second.err, HasSubstr(journal_));
  EXPECT_THAT(second.err, HasSubstr("another run (pid " + std::to_string(pid_) + ")"));
  EXPECT_EQ(std::count(second.err.begin(), second.err.end(), '\n'), 1) << second.err;
  // Recover does not call it interrupted either.
  const Outcome recover = run("recover " + journal_ + " --out " + dir_ + "/r.json");
  EXPECT_EQ(recover.exit_code, 2);
  EXPECT_THAT(recover.err, HasSubstr("is still writing this journal"));
  EXPECT_FALSE(fs::exists(dir_ + "/r.json"));
  // The first run goes on writing its journal: nothing was deleted or interleaved.
  const std::size_t before = completeLines(journal_);
  resume();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (completeLines(journal_) <= before && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GT(completeLines(journal_), before);
  const std::string text = contents(journal_);
  EXPECT_EQ(text.find("\"format\":\"apfm-journal\"", 2), std::string::npos) << "one header";
}

TEST_F(SharedOutput, ARerunAfterAKillKeepsTheOldJournal) {
  startLongRun(4);
  ASSERT_TRUE(WIFSIGNALED(stop(SIGKILL)));
  const std::string old = contents(journal_);
  // A short re-run to the same output.
  std::ofstream(params_) << R"({"max_steps": 3})";
  const Outcome rerun = run(simulateArgs());
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  const std::string aside = dir_ + "/run.json.interrupted-1.journal";
  EXPECT_THAT(rerun.err, HasSubstr("kept as " + aside));
  EXPECT_EQ(contents(aside).substr(0, old.size()), old) << "never truncated";
  EXPECT_TRUE(fs::exists(out_));
  EXPECT_FALSE(fs::exists(journal_)) << "the re-run's own journal goes with its recording";
  const Outcome recovered = run("recover " + aside + " --out " + dir_ + "/r.json");
  EXPECT_EQ(recovered.exit_code, 0) << recovered.err;
}

TEST_F(SharedOutput, SigtermStopsARunWithItsJournalWhole) {
  startLongRun(3);
  const int status = stop(SIGTERM);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_FALSE(fs::exists(out_));
  const std::string text = contents(journal_);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "no line cut short";
  const Outcome recovered = run("recover " + journal_ + " --out " + dir_ + "/r.json");
  EXPECT_EQ(recovered.exit_code, 0) << recovered.err;
  EXPECT_TRUE(recovered.err.empty()) << "no cut line to drop: " << recovered.err;
}

TEST_F(SharedOutput, APlantedSymlinkIsRefusedAndItsTargetKept) {
  const std::string victim = dir_ + "/victim.txt";
  std::ofstream(victim) << "precious\n";
  fs::create_symlink(victim, journal_);
  std::ofstream(params_) << R"({"max_steps": 3})";
  const Outcome r = run(simulateArgs());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("symbolic link"));
  EXPECT_EQ(contents(victim), "precious\n");
  EXPECT_FALSE(fs::exists(out_));
}

}  // namespace
