#include "apfm/background_flusher.h"

#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace apfm {

void BackgroundFlusher::request() {
  {
    const std::lock_guard lock(mutex_);
    if (stopping_) return;
    requested_ = true;
  }
  if (thread_.joinable()) {
    wake_.notify_one();
    return;
  }
  try {
    thread_ = std::thread(&BackgroundFlusher::loop, this);
  } catch (const std::system_error&) {
    // No thread to be had (a process at its limit): the writer's own fsync() flushes it all,
    // only later. Not asked again.
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
}

int BackgroundFlusher::finish() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  return error_;
}

void BackgroundFlusher::loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return requested_ || stopping_; });
    if (!requested_) return;  // stopping, with nothing asked for
    requested_ = false;
    lock.unlock();
    const int failed = ::fdatasync(fd_) == 0 ? 0 : errno;
    lock.lock();
    if (failed != 0 && failed != EINTR && error_ == 0) error_ = failed;
  }
}

}  // namespace apfm
