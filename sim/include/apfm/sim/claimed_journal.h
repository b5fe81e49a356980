#pragma once

#include <memory>
#include <string>

namespace apfm::sim {

/// A journal its owner left behind (JournalFile::State::kDead), held by this process with the
/// same exclusive lock a writer holds, so that while it is claimed no other process offers it,
/// moves it or deletes it: two plotters sharing a journal folder never both recover one run, and
/// neither takes the other's live journal. Reading it is readJournal()'s; this only owns it.
class ClaimedJournal {
 public:
  /// Claims the journal at `path`; nullptr when it is absent, has a live owner (or another
  /// claim), or is not a regular file. Never throws, never follows a symbolic link.
  static std::unique_ptr<ClaimedJournal> claim(const std::string& path);
  /// Lets the journal go (it stays on disk).
  ~ClaimedJournal();
  ClaimedJournal(const ClaimedJournal&) = delete;
  ClaimedJournal& operator=(const ClaimedJournal&) = delete;

  const std::string& path() const { return path_; }
  /// Deletes the journal while still holding it; call only once what it holds is saved, or
  /// when the user threw it away. Throws apfm::Error "<path>: cannot remove: <reason>".
  void remove();

 private:
  ClaimedJournal(std::string path, int fd);

  std::string path_;
  int fd_ = -1;
};

}  // namespace apfm::sim
