#include "apfm/json_file.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>

#include "apfm/atomic_file_writer.h"
#include "apfm/background_flusher.h"
#include "apfm/error.h"
#include "temp_files.h"

namespace apfm {
namespace {

using test::errorOf;
using testing::HasSubstr;

TEST(JsonFile, SyntaxErrorsNameFileLineAndColumn) {
  test::TempDir dir;
  const auto f = dir.write("bad.json", "{\n  \"a\": 1,\n  \"b\": ]\n}");
  const std::string e = errorOf([&] { readJsonFile(f); });
  EXPECT_THAT(e, HasSubstr(f + ": line 3, column 8:"));
}

TEST(JsonFile, EmptyTruncatedAndGarbage) {
  test::TempDir dir;
  EXPECT_THAT(errorOf([&] { readJsonFile(dir.write("e.json", "")); }), HasSubstr("empty"));
  EXPECT_THAT(errorOf([&] { readJsonFile(dir.write("t.json", "{\"forces\": [1, 2")); }),
              HasSubstr("line 1, column"));
  EXPECT_THAT(
      errorOf([&] { readJsonFile(dir.write("g.json", std::string("\x7f\x01\xff\x12", 4))); }),
      HasSubstr("line 1, column 1"));
  // Invalid UTF-8 inside a string.
  EXPECT_THAT(errorOf([&] { readJsonFile(dir.write("u.json", "{\"a\": \"\xc3\x28\"}")); }),
              HasSubstr("line 1"));
  EXPECT_THAT(errorOf([&] { readJsonFile(dir.write("n.json", "{\"a\": NaN}")); }),
              HasSubstr("line 1, column 7"));
}

TEST(JsonFile, ByteOrderMarkIsAccepted) {
  test::TempDir dir;
  EXPECT_EQ(readJsonFile(dir.write("bom.json", "\xEF\xBB\xBF{\"a\": 2}"))["a"], 2);
}

TEST(JsonFile, DuplicateKeysAreRefused) {
  test::TempDir dir;
  EXPECT_THAT(errorOf([&] {
                readJsonFile(dir.write("d.json", "{\"a\": 1, \"b\": {\"a\": 2, \"a\": 3}}"));
              }),
              HasSubstr("duplicate key 'a'"));
  EXPECT_NO_THROW(readJsonFile(dir.write("ok.json", "[{\"a\": 1}, {\"a\": 2}]")));
}

TEST(JsonFile, DeepNestingIsRefusedNotACrash) {
  test::TempDir dir;
  const std::string deep = std::string(300000, '[') + std::string(300000, ']');
  EXPECT_THAT(errorOf([&] { readJsonFile(dir.write("deep.json", deep)); }),
              HasSubstr("nested deeper"));
}

TEST(JsonFile, MissingFilesAndFolders) {
  test::TempDir dir;
  EXPECT_THAT(errorOf([&] { readJsonFile(dir.file("nope.json")); }), HasSubstr("no such file"));
  EXPECT_THAT(errorOf([&] { readJsonFile(dir.path().string()); }), HasSubstr("folder"));
}

TEST(WriteFileAtomic, ReplacesWholeAndLeavesNoTemporary) {
  test::TempDir dir;
  const auto f = dir.write("out.json", "old");
  writeFileAtomic(f, "new content");
  EXPECT_EQ(readTextFile(f), "new content");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
}

TEST(WriteFileAtomic, FailureKeepsThePreviousFile) {
  test::TempDir dir;
  EXPECT_THROW(writeFileAtomic(dir.file("no/such/folder/x.json"), "x"), Error);
  const auto f = dir.write("keep.json", "previous");
  // Writing over a folder fails at the rename and must not leave the temporary behind.
  std::filesystem::create_directory(dir.file("sub"));
  EXPECT_THROW(writeFileAtomic(dir.file("sub"), "x"), Error);
  EXPECT_EQ(readTextFile(f), "previous");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
}

// A writer given up half-way (an exception while the text was being made) leaves the old file
// and no temporary.
TEST(AtomicFileWriter, AbandonedWriteLeavesTheOldFile) {
  test::TempDir dir;
  const auto f = dir.write("run.json", "previous");
  try {
    AtomicFileWriter file(f);
    file.append("half of a ");
    throw Error("the run failed");
  } catch (const Error&) {
  }
  EXPECT_EQ(readTextFile(f), "previous");
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1u);

  AtomicFileWriter file(f);
  file.append("new ");
  file.append("content");
  EXPECT_EQ(readTextFile(f), "previous");  // nothing shows before commit
  file.commit();
  EXPECT_EQ(readTextFile(f), "new content");
  EXPECT_THROW(file.append("more"), Error);
}

// A long file (flushed every few MB, on the flusher's thread, as it is written) is whole after
// commit().
TEST(AtomicFileWriter, ALongFileIsWholeAfterCommit) {
  test::TempDir dir;
  const auto f = dir.file("long.bin");
  std::string piece(1 << 20, '\0');
  {
    AtomicFileWriter file(f);
    for (int i = 0; i < 21; ++i) {
      for (std::size_t k = 0; k < piece.size(); k += 4096) piece[k] = static_cast<char>('a' + i);
      file.append(piece);
    }
    file.commit();
  }
  const std::string back = readTextFile(f);
  ASSERT_EQ(back.size(), 21u << 20);
  for (int i = 0; i < 21; ++i) {
    EXPECT_EQ(back[static_cast<std::size_t>(i) << 20], static_cast<char>('a' + i)) << i;
  }
}

// A flush that fails on the flusher's thread is reported by finish(), which the writer checks
// before its own fsync (Linux reports a writeback error to each open file once). A pipe cannot
// be flushed: fdatasync says EINVAL.
TEST(BackgroundFlusher, AFailedFlushIsReportedByFinish) {
  int ends[2];
  ASSERT_EQ(::pipe(ends), 0);
  {
    BackgroundFlusher flusher(ends[1]);
    flusher.request();
    flusher.request();  // coalesces with the first, or flushes again: either way no hang
    EXPECT_EQ(flusher.finish(), EINVAL);
    EXPECT_EQ(flusher.finish(), EINVAL);  // finishing twice is harmless
    flusher.request();                    // ignored once finished
  }
  ::close(ends[0]);
  ::close(ends[1]);
}

TEST(BackgroundFlusher, FlushesOfAFileSucceed) {
  test::TempDir dir;
  const auto f = dir.file("flushed.bin");
  const int fd = ::open(f.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ASSERT_GE(fd, 0);
  {
    BackgroundFlusher never_asked(fd);
    EXPECT_EQ(never_asked.finish(), 0);
  }
  BackgroundFlusher flusher(fd);
  const std::string piece(1 << 16, 'x');
  for (int i = 0; i < 64; ++i) {
    ASSERT_EQ(::write(fd, piece.data(), piece.size()), static_cast<ssize_t>(piece.size()));
    flusher.request();
  }
  EXPECT_EQ(flusher.finish(), 0);
  ::close(fd);
  EXPECT_EQ(std::filesystem::file_size(f), 64u << 16);
}

}  // namespace
}  // namespace apfm
