#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

namespace apfm {

/// Work cut into numbered blocks, done on several threads and handed over in block order on
/// the calling thread: the shape of every long pass here that solves (or encodes, or
/// compresses) frame after frame and then writes or collects them in order. Thread t does
/// blocks t, t + threads, t + 2 threads, ... (blocks cost about the same, so no queue is
/// needed), with its own state; at most `ahead` blocks are done and not yet consumed, so memory
/// stays bounded whatever the number of blocks.
///
/// `Result` is what one block makes; it is moved from its thread to the caller.
template <typename Result>
class BlockPipeline {
 public:
  /// Block `block` done on thread `thread` (< threads): called on that thread, so state kept
  /// per thread index needs no lock.
  using Work = std::function<Result(std::size_t block, std::size_t thread)>;
  /// Block `block`'s result, in order from block 0, on the calling thread.
  using Consume = std::function<void(std::size_t block, Result&& result)>;

  /// Runs blocks 0 .. blocks - 1 on `threads` threads (at least 1, at most one a block) and
  /// returns when every block has been consumed. The first exception from `work` or `consume`
  /// stops every thread (blocks not yet started are never done) and is rethrown here.
  static void run(std::size_t blocks, std::size_t threads, std::size_t ahead, const Work& work,
                  const Consume& consume) {
    if (blocks == 0) return;
    BlockPipeline pipeline(blocks, std::clamp<std::size_t>(threads, 1, blocks),
                           std::max<std::size_t>(ahead, 1));
    pipeline.go(work, consume);
  }

 private:
  BlockPipeline(std::size_t blocks, std::size_t threads, std::size_t ahead)
      : blocks_(blocks), threads_(threads), ring_(ahead) {}

  void go(const Work& work, const Consume& consume) {
    std::vector<std::thread> workers;
    workers.reserve(threads_);
    for (std::size_t t = 0; t < threads_; ++t) {
      workers.emplace_back([this, t, &work] { doBlocks(t, work); });
    }
    for (std::size_t b = 0; b < blocks_; ++b) {
      std::optional<Result>& slot = ring_[b % ring_.size()];
      std::optional<Result> result;
      {
        std::unique_lock lock(mutex_);
        done_cv_.wait(lock, [&] { return stop_ || slot.has_value(); });
        if (stop_) break;
        result = std::move(slot);
        slot.reset();
        ++consumed_;
      }
      consumed_cv_.notify_all();
      try {
        consume(b, std::move(*result));
      } catch (...) {
        fail(std::current_exception());
        break;
      }
    }
    for (std::thread& worker : workers) worker.join();
    if (failure_) std::rethrow_exception(failure_);
  }

  void doBlocks(std::size_t t, const Work& work) {
    for (std::size_t b = t; b < blocks_; b += threads_) {
      {
        std::unique_lock lock(mutex_);
        consumed_cv_.wait(lock, [&] { return stop_ || b < consumed_ + ring_.size(); });
        if (stop_) return;
      }
      std::optional<Result> result;
      try {
        result.emplace(work(b, t));
      } catch (...) {
        fail(std::current_exception());
        return;
      }
      {
        std::lock_guard lock(mutex_);
        ring_[b % ring_.size()] = std::move(result);
      }
      done_cv_.notify_all();
    }
  }

  void fail(std::exception_ptr failure) {
    {
      std::lock_guard lock(mutex_);
      if (!failure_) failure_ = std::move(failure);
      stop_ = true;
    }
    done_cv_.notify_all();
    consumed_cv_.notify_all();
  }

  const std::size_t blocks_;
  const std::size_t threads_;
  std::vector<std::optional<Result>> ring_;  ///< block b waits in ring_[b % size] until consumed
  std::mutex mutex_;
  std::condition_variable done_cv_;
  std::condition_variable consumed_cv_;
  std::size_t consumed_ = 0;  ///< blocks taken by the consumer
  bool stop_ = false;
  std::exception_ptr failure_;
};

}  // namespace apfm
