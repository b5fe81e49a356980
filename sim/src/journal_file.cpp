#include "apfm/sim/journal_file.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>

#include "apfm/error.h"

namespace apfm::sim {
namespace {

constexpr auto kSyncInterval = std::chrono::seconds(1);
constexpr std::size_t kHeaderPeek = 64 * 1024;

std::string folderOf(const std::string& path) {
  const std::filesystem::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}

/// Makes a new name in the folder last: without it a power cut may lose the link just made.
void syncFolder(const std::string& path) {
  const int dir = ::open(folderOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) return;
  ::fsync(dir);
  ::close(dir);
}

void writeAll(int fd, std::string_view bytes, const std::string& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(path + ": cannot write the journal: " + std::strerror(errno));
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

/// The header's "pid", read from the start of an open journal; 0 when it has none.
long headerPid(int fd) {
  std::string head(kHeaderPeek, '\0');
  const ssize_t n = ::pread(fd, head.data(), head.size(), 0);
  if (n <= 0) return 0;
  head.resize(static_cast<std::size_t>(n));
  head = head.substr(0, head.find('\n'));
  const std::size_t at = head.find("\"pid\":");
  return at == std::string::npos ? 0 : std::strtol(head.c_str() + at + 6, nullptr, 10);
}

/// Opens an existing journal without following a link or blocking on a FIFO; -1 with errno.
int openExisting(const std::string& path, struct stat* st) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return -1;
  if (::fstat(fd, st) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

std::string liveOwnerError(const std::string& path, long pid) {
  return path + ": another run" + (pid > 0 ? " (pid " + std::to_string(pid) + ")" : "") +
         " is writing this journal now: wait for it to end, or write to another file";
}

std::string notJournalError(const std::string& path) {
  return path +
         ": a symbolic link or a file that is not a journal has the journal's name; it is not "
         "followed or touched: move it away";
}

/// Moves the dead journal at `path` to the first free aside name, holding its lock meanwhile so
/// that two processes never move (or one moves while another claims) the same journal. Returns
/// the new name, or "" when it turned out to be live or gone.
std::string moveAside(const std::string& path) {
  struct stat st = {};
  const int fd = openExisting(path, &st);
  if (fd < 0) return {};
  if (!S_ISREG(st.st_mode) || ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return {};
  }
  struct stat now = {};
  std::string moved;
  if (::lstat(path.c_str(), &now) == 0 && now.st_ino == st.st_ino && now.st_dev == st.st_dev) {
    for (int n = 1; n < 10000 && moved.empty(); ++n) {
      const std::string aside = JournalFile::asidePath(path, n);
      if (::renameat2(AT_FDCWD, path.c_str(), AT_FDCWD, aside.c_str(), RENAME_NOREPLACE) == 0) {
        moved = aside;
      } else if (errno != EEXIST) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw Error(path + ": cannot move the interrupted run's journal aside: " + why);
      }
    }
  }
  ::close(fd);
  return moved;
}

}  // namespace

std::string JournalFile::asidePath(const std::string& journal_path, int n) {
  const std::string suffix = ".journal";
  std::string base = journal_path;
  if (base.size() > suffix.size() &&
      base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
    base.resize(base.size() - suffix.size());
  }
  return base + ".interrupted-" + std::to_string(n) + suffix;
}

JournalFile::Probe JournalFile::probe(const std::string& path) {
  struct stat st = {};
  const int fd = openExisting(path, &st);
  if (fd < 0) {
    return {errno == ENOENT ? State::kAbsent : State::kNotJournal, 0};
  }
  Probe p;
  if (!S_ISREG(st.st_mode)) {
    p.state = State::kNotJournal;
  } else if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    p.state = State::kLive;
  } else {
    p.state = State::kDead;
  }
  if (p.state != State::kNotJournal) p.owner_pid = headerPid(fd);
  ::close(fd);
  return p;
}

JournalFile::JournalFile(const std::string& path, std::string_view header,
                         std::vector<std::string>* warnings)
    : path_(path) {
  const std::filesystem::path target(path_);
  const std::string dir = folderOf(path_);
  // The journal is made whole and locked under a name of its own, then linked to its name.
  std::random_device entropy;
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = (std::filesystem::path(dir) /
           ("." + target.filename().string() + ".new-" + std::to_string(entropy())))
              .string();
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd < 0 && errno != EEXIST) {
      throw Error(path_ + ": cannot create the journal: " + std::strerror(errno));
    }
  }
  if (fd < 0) throw Error(path_ + ": cannot create the journal: no free temporary name");
  auto fail = [&](const std::string& message) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw Error(message);
  };
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    fail(path_ + ": cannot lock the journal: " + std::strerror(errno));
  }
  try {
    writeAll(fd, header, path_);
  } catch (const Error& error) {
    fail(error.what());
  }
  for (int attempt = 0;; ++attempt) {
    if (::link(tmp.c_str(), path_.c_str()) == 0) break;
    if (errno != EEXIST) fail(path_ + ": cannot create the journal: " + std::strerror(errno));
    if (attempt >= 8) fail(path_ + ": cannot create the journal: its name keeps being taken");
    const Probe there = probe(path_);
    if (there.state == State::kLive) fail(liveOwnerError(path_, there.owner_pid));
    if (there.state == State::kNotJournal) fail(notJournalError(path_));
    if (there.state == State::kDead) {
      std::string moved;
      try {
        moved = moveAside(path_);
      } catch (const Error& error) {
        fail(error.what());
      }
      if (!moved.empty() && warnings) {
        warnings->push_back(path_ + ": an interrupted run's journal was there; kept as " + moved +
                            " (apfm recover reads it)");
      }
    }
  }
  ::unlink(tmp.c_str());
  syncFolder(path_);
  fd_ = fd;
  last_sync_ = std::chrono::steady_clock::now();
}

JournalFile::~JournalFile() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalFile::append(std::string_view line) {
  if (fd_ < 0) throw Error(path_ + ": cannot write the journal: it is closed");
  writeAll(fd_, line, path_);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ >= kSyncInterval) {
    last_sync_ = now;
    sync();
  }
}

void JournalFile::sync() {
  if (fd_ >= 0 && ::fdatasync(fd_) != 0) {
    throw Error(path_ + ": cannot write the journal: fdatasync: " + std::strerror(errno));
  }
}

void JournalFile::remove() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());
  ::close(fd_);
  fd_ = -1;
}

}  // namespace apfm::sim
