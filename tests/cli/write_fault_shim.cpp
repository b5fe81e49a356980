// A fault injector for the checked-write tests, loaded with LD_PRELOAD: it stands in for libc's
// write() and fsync() and makes them fail as a full or failing disk would, for files inside one
// folder only (so that the program's own stderr still reaches the test).
//   APFM_FAULT_DIR=D            the folder whose files fail (required; nothing fails without it)
//   APFM_FAULT_WRITE_BYTES=N    writes fail with ENOSPC once N bytes went to files in D
//   APFM_FAULT_FSYNC=1          fsync() of a file in D fails with EIO
#include <dlfcn.h>
#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <atomic>
#include <cstddef>

namespace {

using WriteFn = ssize_t (*)(int, const void*, size_t);
using FsyncFn = int (*)(int);

std::atomic<long long> written{0};

/// True when `fd` is a file strictly inside APFM_FAULT_DIR.
bool faulty(int fd) {
  const char* dir = getenv("APFM_FAULT_DIR");
  if (!dir || !*dir) return false;
  char link[64];
  snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  char target[PATH_MAX];
  const ssize_t n = readlink(link, target, sizeof target - 1);
  if (n <= 0) return false;
  target[n] = '\0';
  const std::size_t len = strlen(dir);
  return strncmp(target, dir, len) == 0 && target[len] == '/';
}

}  // namespace

extern "C" ssize_t write(int fd, const void* buf, size_t count) {
  static const WriteFn real = reinterpret_cast<WriteFn>(dlsym(RTLD_NEXT, "write"));
  const char* limit = getenv("APFM_FAULT_WRITE_BYTES");
  if (limit && faulty(fd)) {
    const long long cap = atoll(limit);
    const long long before = written.load();
    if (before >= cap) {
      errno = ENOSPC;
      return -1;
    }
    // A short write up to the cap, as a filling disk gives; the next one fails.
    const long long room = cap - before;
    const size_t n = count > static_cast<size_t>(room) ? static_cast<size_t>(room) : count;
    const ssize_t done = real(fd, buf, n);
    if (done > 0) written += done;
    return done;
  }
  return real(fd, buf, count);
}

extern "C" int fsync(int fd) {
  static const FsyncFn real = reinterpret_cast<FsyncFn>(dlsym(RTLD_NEXT, "fsync"));
  const char* fail = getenv("APFM_FAULT_FSYNC");
  if (fail && *fail == '1' && faulty(fd)) {
    errno = EIO;
    return -1;
  }
  return real(fd);
}
