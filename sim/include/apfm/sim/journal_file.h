#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace apfm::sim {

/// One journal on disk (recorder.h has its lines) and its ownership: the process that writes a
/// journal holds an exclusive flock(2) on it for as long as it lives, so any other process can
/// tell a live journal (locked) from one its owner left behind when it died (not locked).
///
/// Safety, for journals in shared folders such as /tmp:
/// - A journal is created under a temporary name with O_CREAT | O_EXCL | O_NOFOLLOW, locked and
///   given its header there, then link(2)ed to its name: it appears whole and already owned, and
///   link never follows a symbolic link planted at the name (it fails with EEXIST instead).
/// - An existing journal is never truncated or written: a live owner's is left alone (an
///   error); one of a dead owner is moved aside to `<output>.interrupted-N.journal` (with a
///   warning), so that it can still be recovered; a symbolic link or anything but a regular file
///   at the name is refused.
///
/// Durability: every line is write(2)n whole before append() returns, so a kill -9 loses at
/// most the line in flight; the file is fdatasync(2)ed at most once a second (at the first
/// append after a second has passed) and on sync(), so a power cut loses at most about the last
/// second of lines. Syncing each line would cost a disk flush per scan (milliseconds on a disk,
/// more than a scan's simulation).
class JournalFile {
 public:
  /// What is at a journal's path.
  enum class State {
    kAbsent,      ///< nothing
    kLive,        ///< a journal whose owner still runs (this process included)
    kDead,        ///< a journal nobody holds: its owner died
    kNotJournal,  ///< a symbolic link, a folder, a device...: never followed, never touched
  };
  struct Probe {
    State state = State::kAbsent;
    long owner_pid = 0;  ///< the header's "pid" when known, else 0
  };

  /// Creates the journal at `path` with `header` (its first line, newline included) as
  /// described above; a dead owner's journal there is moved aside first, with a line in
  /// `warnings`. Throws apfm::Error "<path>: <what>" for a live owner, a link or other file at
  /// the name, or any failing system call.
  JournalFile(const std::string& path, std::string_view header,
              std::vector<std::string>* warnings = nullptr);
  /// Closes the file (and so gives up ownership) but leaves it in place: a run that did not end
  /// keeps its journal for recovery.
  ~JournalFile();
  JournalFile(const JournalFile&) = delete;
  JournalFile& operator=(const JournalFile&) = delete;

  const std::string& path() const { return path_; }
  /// Writes `line` whole. Throws apfm::Error "<path>: cannot write the journal: <reason>".
  void append(std::string_view line);
  /// Flushes what was written to the disk (fdatasync). Throws apfm::Error.
  void sync();
  /// Removes the journal while still owning it (nobody can take it in between), then closes it.
  /// Call only once what it holds is saved elsewhere, or to be thrown away.
  void remove();

  /// What is at `path`, without changing it (opened read-only, never following a link).
  static Probe probe(const std::string& path);
  /// Where a dead journal at `journal_path` (`<output>.journal`) is moved: the first free
  /// `<output>.interrupted-N.journal`, N = 1, 2...
  static std::string asidePath(const std::string& journal_path, int n);

 private:
  std::string path_;
  int fd_ = -1;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace apfm::sim
