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

using apfm::test::completeLines;

// A real `apfm simulate`, killed with SIGKILL in the middle of its run: the journal beside the
// output must hold every finished scan, `apfm recover` must turn it into a recording, and the
// output itself must not exist half-written.
TEST(KillMidRun, JournalSurvivesAndIsRecovered) {
  const std::string dir = testing::TempDir() + "/apfm_kill";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string params = dir + "/slow.json";
  // 3600 beams: the recovered frames must be whole however wide the scan.
  std::ofstream(params)
      << R"({"lidar_beams": 3600, "lidar_increment_deg": 0.1, "lidar_angle_min_deg": -179.9})";
  const std::string out = dir + "/run.json";
  const std::string journal = out + ".journal";
  const std::string room = std::string(APFM_SAMPLES_DIR) + "/rooms/corridor.json";
  std::vector<std::string> args = {APFM_CLI,   "simulate", "--room", room,
                                   "--params", params,     "--out",  out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, APFM_CLI, nullptr, nullptr, argv.data(), environ), 0);

  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (completeLines(journal) < 6 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // Paused first: a step takes a few milliseconds, and the kill must find the run still going.
  kill(pid, SIGSTOP);
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
  EXPECT_FALSE(std::filesystem::exists(out)) << "no half-written recording";
  const std::size_t lines = completeLines(journal);
  ASSERT_GE(lines, 6u);

  const std::string recovered = dir + "/recovered.json";
  const std::string cmd = std::string(APFM_CLI) + " recover " + journal + " --out " + recovered +
                          " > " + dir + "/recover.out 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream in(recovered);
  const auto run = nlohmann::json::parse(in);
  // Every finished scan is there: one frame per complete journal line after the header.
  EXPECT_EQ(run["forces"].size(), lines - 1);
  EXPECT_EQ(run["lidar"].size(), lines - 1);
  EXPECT_EQ(run["meta"]["status"], "interrupted");
  EXPECT_EQ(run["forces"][0]["total"].size(), 3600u);
  EXPECT_EQ(run["forces"][lines - 2]["time"], static_cast<double>(lines - 2));
  std::filesystem::remove_all(dir);
}

TEST(Recover, BadJournalsAreOneLineErrors) {
  const std::string dir = testing::TempDir() + "/apfm_recover_" + std::to_string(getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& text) {
    const std::string j = dir + "/bad.journal";
    std::ofstream(j, std::ios::binary) << text;
    return std::system(
        (std::string(APFM_CLI) + " recover " + j + " --out " + dir + "/never.json > /dev/null 2>&1")
            .c_str());
  };
  EXPECT_NE(run(""), 0);
  EXPECT_NE(run("{\"format\": \"other\"}\n"), 0);
  EXPECT_NE(run("{\"format\": \"apfm-journal\", \"version\": 1}\nnot json\n{}\n"), 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/never.json"));
  // A header alone (killed before the first scan) recovers an empty recording.
  EXPECT_EQ(run("{\"format\": \"apfm-journal\", \"version\": 1}\n{\"frame\": 0, \"forc"), 0);
  std::filesystem::remove_all(dir);
}

}  // namespace
