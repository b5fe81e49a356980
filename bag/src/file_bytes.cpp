#include "file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <utility>

#include "apfm/error.h"
#include "apfm/fifo_notice.h"
#include "apfm/input_files.h"

namespace apfm::bag {

FileBytes FileBytes::map(const std::string& path) {
  // Without blocking: a FIFO where a bag file was expected is refused, not waited on.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(path + ": cannot open: " + std::strerror(errno));
  InputFiles::note(path);  // no output may replace it (the one output guard)
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Error(path + ": cannot open: not a regular file");
  }
  FileBytes f;
  f.size_ = static_cast<std::size_t>(st.st_size);
  if (f.size_ > 0) {
    void* p = ::mmap(nullptr, f.size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      const int err = errno;
      ::close(fd);
      throw Error(path + ": cannot map: " + std::strerror(err));
    }
    f.data_ = static_cast<const std::byte*>(p);
    f.mapped_ = true;
  }
  ::close(fd);
  return f;
}

void FileBytes::release(std::span<const std::byte> part) const {
  if (!mapped_ || part.empty()) return;
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto base = reinterpret_cast<std::uintptr_t>(data_);
  const auto first = reinterpret_cast<std::uintptr_t>(part.data());
  const auto last = first + part.size();
  if (first < base || last > base + size_) return;
  // Whole pages around the part: a page it shares with a neighbour is clean and comes back from
  // the file when read again, so dropping it is safe.
  const std::uintptr_t from = first / page * page;
  const std::uintptr_t to =
      std::min((last + page - 1) / page * page, (base + size_ + page - 1) / page * page);
  (void)::madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED);
}

FileBytes FileBytes::own(std::vector<std::byte> bytes) {
  FileBytes f;
  f.owned_ = std::move(bytes);
  f.data_ = f.owned_.data();
  f.size_ = f.owned_.size();
  return f;
}

FileBytes::FileBytes(FileBytes&& other) noexcept { *this = std::move(other); }

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept {
  if (this == &other) return *this;
  if (mapped_) ::munmap(const_cast<std::byte*>(data_), size_);
  mapped_ = std::exchange(other.mapped_, false);
  owned_ = std::move(other.owned_);
  size_ = std::exchange(other.size_, 0);
  data_ = std::exchange(other.data_, nullptr);
  if (!mapped_) data_ = owned_.empty() ? nullptr : owned_.data();
  return *this;
}

FileBytes::~FileBytes() {
  if (mapped_) ::munmap(const_cast<std::byte*>(data_), size_);
}

std::vector<std::byte> readFileHead(const std::string& path, std::size_t n) {
  // A FIFO has no head to peek at: its bytes are read once, by the reader that takes it.
  if (FifoNotice::isStream(path)) return {};
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return {};
  struct stat st {};
  std::vector<std::byte> head;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    head.resize(n);
    std::size_t got = 0;
    while (got < n) {
      const ssize_t r = ::read(fd, head.data() + got, n - got);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) break;
      got += static_cast<std::size_t>(r);
    }
    head.resize(got);
  }
  ::close(fd);
  return head;
}

}  // namespace apfm::bag
