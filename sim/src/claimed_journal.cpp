#include "apfm/sim/claimed_journal.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "apfm/error.h"

namespace apfm::sim {

ClaimedJournal::ClaimedJournal(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}

std::unique_ptr<ClaimedJournal> ClaimedJournal::claim(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st = {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || ::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return nullptr;
  }
  // The name may have been moved on to another file between open and flock.
  struct stat now = {};
  if (::lstat(path.c_str(), &now) != 0 || now.st_ino != st.st_ino || now.st_dev != st.st_dev) {
    ::close(fd);
    return nullptr;
  }
  return std::unique_ptr<ClaimedJournal>(new ClaimedJournal(path, fd));
}

ClaimedJournal::~ClaimedJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void ClaimedJournal::remove() {
  if (fd_ < 0) return;
  if (::unlink(path_.c_str()) != 0 && errno != ENOENT) {
    throw Error(path_ + ": cannot remove: " + std::strerror(errno));
  }
  ::close(fd_);
  fd_ = -1;
}

}  // namespace apfm::sim
