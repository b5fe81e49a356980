#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace apfm {

class BackgroundFlusher;

/// The one checked-write path of every file the programs write (command line and plotter): readers
/// only ever see the old file or the whole new one. The pieces go to a temporary file
/// ".<name>.tmp-<pid>-XXXXXX" in the same folder, each write checked; commit() fsyncs it, renames
/// it over the path and fsyncs the folder, so after commit() returns the new file survives a
/// power cut. A long file is flushed to disk as it is written (every few MB, on a thread of its
/// own), so that the disk works while the program goes on and commit() waits only for the tail.
/// Destroyed without commit() (an error, an exception on the way), it removes the temporary file
/// and leaves an existing file at the path as it was. Every failure throws apfm::Error "<path>:
/// <step> failed: <OS reason>". The path is refused when it is an input of the program
/// (InputFiles). Temporaries of this naming whose owner process is gone (a writer killed mid-write)
/// are removed by the first writer to the folder.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void append(std::string_view bytes);
  /// Makes the file the path's; nothing may be appended after.
  void commit();

 private:
  [[noreturn]] void fail(const char* step);

  std::string path_;
  std::string dir_;
  std::string tmp_path_;
  int fd_ = -1;
  std::size_t written_ = 0;     ///< bytes appended so far
  std::size_t flushed_to_ = 0;  ///< bytes whose flush has been asked for
  std::unique_ptr<BackgroundFlusher> flusher_;
};

}  // namespace apfm
