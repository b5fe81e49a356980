#pragma once

#include <condition_variable>
#include <mutex>
#include <thread>

namespace apfm {

/// Makes a file's data durable while its writer goes on writing: each request() has a thread of
/// its own fdatasync() the descriptor, so that the writer's final fsync() finds little left to
/// flush. On a disk with a write cache (a virtual disk above all) the flush, not the writeback,
/// is the cost: for a 200 MB file about 0.1 s, proportional to the bytes not yet flushed. The
/// thread starts at the first request, so small files never make one. Requests that arrive
/// while a flush runs coalesce into one more flush. The descriptor must stay open until
/// finish() has returned.
class BackgroundFlusher {
 public:
  explicit BackgroundFlusher(int fd) : fd_(fd) {}
  ~BackgroundFlusher() { (void)finish(); }
  BackgroundFlusher(const BackgroundFlusher&) = delete;
  BackgroundFlusher& operator=(const BackgroundFlusher&) = delete;

  /// Asks for a flush of everything written so far; never waits for one.
  void request();
  /// Stops the thread once the flushes asked for are done (requests coalesced) and returns the
  /// errno of the first flush that failed, or 0; later requests are ignored. A failed flush is
  /// reported here only: Linux reports a writeback error to each open file once, so the writer's
  /// own fsync() might not see it again.
  int finish();

 private:
  void loop();

  int fd_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool requested_ = false;
  bool stopping_ = false;
  int error_ = 0;
  std::thread thread_;
};

}  // namespace apfm
