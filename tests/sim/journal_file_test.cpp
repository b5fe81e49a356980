// Journals in shared folders (issue 18): never follow a planted link, never truncate another
// owner's journal, one owner at a time, a dead owner's journal moved aside and not lost.
#include "apfm/sim/journal_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "apfm/error.h"
#include "apfm/sim/claimed_journal.h"
#include "apfm/sim/journal_reader.h"
#include "apfm/sim/navigator.h"
#include "apfm/sim/recorder.h"
#include "apfm/sim/room_file.h"
#include "temp_files.h"

namespace apfm::sim {
namespace {

namespace fs = std::filesystem;
using State = JournalFile::State;
using testing::HasSubstr;

std::string contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// A recorder with `steps` frames of the corridor journalled to `out`.
std::unique_ptr<Recorder> journalled(const std::string& out, int steps,
                                     std::vector<std::string>* warnings = nullptr) {
  const Room room = readRoomFile(APFM_SAMPLES_DIR "/rooms/corridor.json");
  Navigator nav(room, Parameters{});
  auto rec = std::make_unique<Recorder>(Parameters{}, roomToJson(room));
  rec->openJournal(out, warnings);
  for (int i = 0; i < steps; ++i) {
    nav.step();
    rec->addFrame(nav.frames().back());
  }
  return rec;
}

TEST(JournalFile, APlantedSymlinkIsNotFollowed) {
  test::TempDir dir;
  const std::string victim = dir.write("victim.txt", "precious\n");
  const std::string out = dir.file("run.json");
  fs::create_symlink(victim, Recorder::journalPath(out));
  const std::string error = test::errorOf([&] { journalled(out, 1); });
  EXPECT_THAT(error, HasSubstr("run.json.journal"));
  EXPECT_THAT(error, HasSubstr("symbolic link"));
  EXPECT_EQ(contents(victim), "precious\n");
  EXPECT_TRUE(fs::is_symlink(Recorder::journalPath(out)));
  EXPECT_EQ(JournalFile::probe(Recorder::journalPath(out)).state, State::kNotJournal);
  // A dangling link is no better: nothing is created where it points.
  const std::string out2 = dir.file("run2.json");
  fs::create_symlink(dir.file("created-by-link"), Recorder::journalPath(out2));
  EXPECT_THAT(test::errorOf([&] { journalled(out2, 1); }), HasSubstr("symbolic link"));
  EXPECT_FALSE(fs::exists(dir.file("created-by-link")));
}

TEST(JournalFile, ASecondOwnerLeavesTheLiveJournalAlone) {
  test::TempDir dir;
  const std::string out = dir.file("run.json");
  const auto first = journalled(out, 3);
  const std::string before = contents(Recorder::journalPath(out));
  const JournalFile::Probe probe = JournalFile::probe(Recorder::journalPath(out));
  EXPECT_EQ(probe.state, State::kLive);
  EXPECT_EQ(probe.owner_pid, static_cast<long>(::getpid()));
  const std::string error = test::errorOf([&] { journalled(out, 1); });
  EXPECT_THAT(error, HasSubstr("another run (pid " + std::to_string(::getpid()) + ")"));
  EXPECT_EQ(contents(Recorder::journalPath(out)), before);
  // Nobody can claim it for recovery either.
  EXPECT_EQ(ClaimedJournal::claim(Recorder::journalPath(out)), nullptr);
  // And it goes on growing for its owner.
  const Room room = readRoomFile(APFM_SAMPLES_DIR "/rooms/corridor.json");
  Navigator nav(room, Parameters{});
  nav.step();
  first->addFrame(nav.frames().back());
  EXPECT_GT(contents(Recorder::journalPath(out)).size(), before.size());
}

TEST(JournalFile, ARerunAfterAKillMovesTheOldJournalAside) {
  test::TempDir dir;
  const std::string out = dir.file("run.json");
  journalled(out, 4);  // destroyed without write(): what a kill leaves
  const std::string old = contents(Recorder::journalPath(out));
  EXPECT_EQ(JournalFile::probe(Recorder::journalPath(out)).state, State::kDead);
  std::vector<std::string> warnings;
  std::unique_ptr<Recorder> second = journalled(out, 1, &warnings);
  const std::string aside = dir.file("run.json.interrupted-1.journal");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr(aside));
  EXPECT_EQ(contents(aside), old) << "never truncated";
  EXPECT_EQ(readJournal(aside).frames.size(), 4u);
  EXPECT_EQ(readJournal(Recorder::journalPath(out)).frames.size(), 1u);
  // A third run after a second kill takes the next free name.
  second.reset();
  warnings.clear();
  const auto third = journalled(out, 1, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr(dir.file("run.json.interrupted-2.journal")));
  EXPECT_EQ(readJournal(aside).frames.size(), 4u);
  EXPECT_EQ(readJournal(dir.file("run.json.interrupted-2.journal")).frames.size(), 1u);
}

TEST(JournalFile, AClaimHoldsADeadJournalUntilItIsRemoved) {
  test::TempDir dir;
  const std::string out = dir.file("run.json");
  journalled(out, 2);
  const std::string journal = Recorder::journalPath(out);
  auto claim = ClaimedJournal::claim(journal);
  ASSERT_NE(claim, nullptr);
  // Claimed: a second claim, and a new run wanting the name, both keep off.
  EXPECT_EQ(ClaimedJournal::claim(journal), nullptr);
  EXPECT_EQ(JournalFile::probe(journal).state, State::kLive);
  EXPECT_THAT(test::errorOf([&] { journalled(out, 1); }), HasSubstr("another run"));
  EXPECT_TRUE(fs::exists(journal));
  claim->remove();
  EXPECT_FALSE(fs::exists(journal));
}

TEST(JournalFile, WriteRemovesTheJournalOnlyAfterTheRecording) {
  test::TempDir dir;
  const std::string out = dir.file("run.json");
  auto rec = journalled(out, 2);
  rec->finish("stuck", Pose2D{});
  rec->write(out);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(Recorder::journalPath(out)));
  EXPECT_EQ(JournalFile::probe(Recorder::journalPath(out)).state, State::kAbsent);
  // No temporary file of the journal's making is left in the folder.
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().filename().string().find(".new-"), std::string::npos) << entry.path();
  }
}

TEST(JournalFile, MembersOfTheWrongTypeAreOneLineErrors) {
  // Found by fuzz_journal: a frame number that is an object threw nlohmann's type_error, which
  // no caller expects (it ended the program).
  test::TempDir dir;
  const std::string head = R"({"format":"apfm-journal","version":1})"
                           "\n";
  const std::string forces = R"("forces":{"angles":[],"repulsive":[],"attractive":[],"total":[]})";
  const struct {
    std::string text;
    std::string said;
  } cases[] = {
      {head + R"({"frame":{},)" + forces + "}\n", "line 2: frame {} where frame 0 was due"},
      {head + R"({"frame":"0",)" + forces + "}\n", "line 2: frame \"0\" where frame 0 was due"},
      {head + R"({"frame":0.5,)" + forces + "}\n", "line 2: frame 0.5 where frame 0 was due"},
      {head + R"({)" + forces + "}\n", "line 2: frame null where frame 0 was due"},
      {R"({"format":5})"
       "\n",
       "line 1: not an apfm journal"},
      {R"({"format":{"a":1}})"
       "\n",
       "line 1: not an apfm journal"},
  };
  for (const auto& c : cases) {
    const std::string path = dir.write("bad.journal", c.text);
    const std::string error = test::errorOf([&] { readJournal(path); });
    EXPECT_THAT(error, HasSubstr(path + ": " + c.said)) << c.text;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace apfm::sim
