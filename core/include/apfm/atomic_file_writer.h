#pragma once

#include <string>
#include <string_view>

namespace apfm {

/// Writes a file in pieces so that readers only ever see the old file or the whole new one: the
/// pieces go to a temporary file in the same folder, and commit() flushes it to disk and renames
/// it over the path. Destroyed without commit() (an error, an exception on the way), it removes
/// the temporary file and leaves an existing file at the path as it was. Every failure throws
/// apfm::Error "<path>: <step> failed: <reason>".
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
  std::string tmp_path_;
  int fd_ = -1;
};

}  // namespace apfm
