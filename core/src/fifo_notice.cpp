#include "apfm/fifo_notice.h"

#include <sys/stat.h>

#include <atomic>
#include <cstdio>

namespace apfm {
namespace {

std::string& programName() {
  static std::string name;
  return name;
}

std::atomic<bool>& enabled() {
  static std::atomic<bool> on{false};
  return on;
}

}  // namespace

void FifoNotice::enable(const std::string& program) {
  programName() = program;
  enabled().store(true);
}

void FifoNotice::beforeOpening(const std::string& path) {
  if (!enabled().load()) return;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISFIFO(st.st_mode)) return;
  // One write of the whole line, flushed at once: the writer at the other end may be a person.
  const std::string line = programName() + ": waiting for data on FIFO " + path + "\u2026\n";
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
}

bool FifoNotice::isStream(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

}  // namespace apfm
