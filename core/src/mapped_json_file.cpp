#include "mapped_json_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string_view>

#include "apfm/fifo_notice.h"
#include "apfm/input_files.h"

namespace apfm {

bool MappedJsonFile::open(const std::string& path) {
  // Only a regular file is mapped: opening a FIFO would block, or take its writer's data away
  // from the reader that comes next.
  if (FifoNotice::isStream(path)) return false;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  InputFiles::note(path);
  struct stat st {};
  const long page = ::sysconf(_SC_PAGESIZE);
  bool ok = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  const std::size_t size = ok ? static_cast<std::size_t>(st.st_size) : 0;
  // Bytes past the end of a mapping are zeros up to the end of its last page, and no further.
  const std::size_t slack = size % static_cast<std::size_t>(page);
  if (ok && size > 0 && slack != 0 &&
      static_cast<std::size_t>(page) - slack >= simdjson::SIMDJSON_PADDING) {
    void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (map != MAP_FAILED) {
      map_ = map;
      map_size_ = size;
      data_ = static_cast<const char*>(map);
      size_ = size;
    }
  }
  ::close(fd);
  if (!ok) return false;
  if (!map_) {
    if (simdjson::padded_string::load(path).get(copy_) != simdjson::SUCCESS) return false;
    data_ = copy_.data();
    size_ = copy_.size();
  }
  file_size_ = size_;
  if (size_ >= 3 && std::string_view(data_, 3) == "\xEF\xBB\xBF") {
    data_ += 3;
    size_ -= 3;
  }
  return true;
}

MappedJsonFile::~MappedJsonFile() {
  if (map_) ::munmap(map_, map_size_);
}

simdjson::padded_string_view MappedJsonFile::json() const {
  return simdjson::padded_string_view(data_, size_, size_ + simdjson::SIMDJSON_PADDING);
}

}  // namespace apfm
