#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

namespace apfm::sim {

/// The whole of a file the reader reached on its own (an include, a mesh's side file): only a
/// regular file, opened without blocking (a FIFO is refused, not waited on), of at most
/// `max_bytes`. Returns false with `why` ("cannot open: ...", "not a regular file ...", "N MiB,
/// over ..."). Header-only: the SDFormat module and apfm_sim both compile the readers that use
/// it, and neither links the other (nor apfm_core).
inline bool readRegularFile(const std::string& path, std::uintmax_t max_bytes, std::string& text,
                            std::string& why) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    why = std::string("cannot open: ") + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    why = "not a regular file (a FIFO, device or socket)";
    return false;
  }
  const auto size = static_cast<std::uintmax_t>(st.st_size);
  if (size > max_bytes) {
    ::close(fd);
    why = std::to_string(size >> 20) + " MiB, over the " + std::to_string(max_bytes >> 20) +
          " MiB allowed";
    return false;
  }
  text.assign(static_cast<std::size_t>(size), '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(got);  // a file that shrank meanwhile is read as far as it goes
  return true;
}

}  // namespace apfm::sim
