#include "apfm/atomic_file_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <vector>

#include "apfm/background_flusher.h"
#include "apfm/error.h"
#include "apfm/input_files.h"

namespace apfm {
namespace {

constexpr std::string_view kTmpMark = ".tmp-";

/// The pid in a temporary's name ".<file>.tmp-<pid>-XXXXXX", or 0 when the name is not ours.
long ownerOf(std::string_view name) {
  if (name.size() < 2 || name[0] != '.') return 0;
  const std::size_t mark = name.rfind(kTmpMark);
  if (mark == std::string_view::npos || mark == 0) return 0;
  const std::string_view rest = name.substr(mark + kTmpMark.size());
  const std::size_t dash = rest.find('-');
  if (dash == std::string_view::npos || rest.size() - dash - 1 != 6) return 0;
  long pid = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + dash, pid);
  if (ec != std::errc() || end != rest.data() + dash || pid <= 0) return 0;
  return pid;
}

/// A writer killed between mkstemp and rename (kill -9, a power cut) leaves its temporary; the
/// next writer to the folder removes those whose owner is gone. Once per folder and process: an
/// evaluation writes hundreds of files into one folder.
void removeStaleTemporaries(const std::filesystem::path& dir) {
  static std::mutex mutex;
  static std::set<std::string> swept;
  {
    const std::lock_guard lock(mutex);
    if (!swept.insert(std::filesystem::absolute(dir).lexically_normal().string()).second) return;
  }
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec);
       !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const long pid = ownerOf(name);
    if (pid == 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours
    std::error_code ignored;
    if (it->is_regular_file(ignored)) std::filesystem::remove(it->path(), ignored);
  }
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  namespace fs = std::filesystem;
  InputFiles::checkOutput(path_);
  const fs::path target(path_);
  dir_ = target.has_parent_path() ? target.parent_path().string() : std::string(".");
  removeStaleTemporaries(dir_);
  // The owner's pid in the name lets the next writer tell a live writer's file from a dead one's.
  const std::string tmpl =
      (fs::path(dir_) / ("." + target.filename().string() + std::string(kTmpMark) +
                         std::to_string(::getpid()) + "-XXXXXX"))
          .string();
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  fd_ = ::mkstemp(name.data());
  if (fd_ < 0) throw Error(path_ + ": cannot write: " + std::strerror(errno));
  tmp_path_ = name.data();
}

AtomicFileWriter::~AtomicFileWriter() {
  flusher_.reset();  // its thread may be flushing fd_
  if (fd_ >= 0) {
    ::close(fd_);
    ::unlink(tmp_path_.c_str());
  }
}

void AtomicFileWriter::fail(const char* step) {
  const std::string why = std::strerror(errno);
  flusher_.reset();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(tmp_path_.c_str());
  throw Error(path_ + ": " + step + " failed: " + why);
}

void AtomicFileWriter::append(std::string_view bytes) {
  if (fd_ < 0) throw Error(path_ + ": write failed: the file is already closed");
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    if (n == 0) {
      errno = ENOSPC;  // a write that makes no progress would loop forever
      fail("write");
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
    written_ += static_cast<std::size_t>(n);
  }
  // The flush of what is written starts now rather than at commit()'s fsync, which would then
  // wait for the whole file: on a disk with a write cache that wait is the flush itself.
  constexpr std::size_t kFlushBytes = std::size_t{8} << 20;
  if (written_ - flushed_to_ >= kFlushBytes) {
    if (!flusher_) flusher_ = std::make_unique<BackgroundFlusher>(fd_);
    flusher_->request();
    flushed_to_ = written_;
  }
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw Error(path_ + ": write failed: the file is already closed");
  if (flusher_) {
    const int flush_error = flusher_->finish();
    flusher_.reset();
    if (flush_error != 0) {
      errno = flush_error;
      fail("fsync");
    }
  }
  if (::fchmod(fd_, 0644) != 0) fail("chmod");
  if (::fsync(fd_) != 0) fail("fsync");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp_path_.c_str());
    throw Error(path_ + ": close failed: " + why);
  }
  // Checked again: an input may have appeared at the path while the content was written.
  try {
    InputFiles::checkOutput(path_);
  } catch (...) {
    ::unlink(tmp_path_.c_str());
    throw;
  }
  if (::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp_path_.c_str());
    throw Error(path_ + ": cannot write: " + why);
  }
  // The rename is durable only once the folder's entry is on disk.
  const int dir = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir < 0) throw Error(path_ + ": fsync of the folder failed: " + std::strerror(errno));
  const int synced = ::fsync(dir);
  const int saved = errno;
  ::close(dir);
  if (synced != 0) throw Error(path_ + ": fsync of the folder failed: " + std::strerror(saved));
}

}  // namespace apfm
