#include "apfm/block_pipeline.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace apfm {
namespace {

// Blocks that take uneven times, so that threads finish out of order.
void unevenPause(std::size_t block) {
  std::this_thread::sleep_for(std::chrono::microseconds((block * 7919) % 5 * 200));
}

TEST(BlockPipeline, ResultsComeInBlockOrderWhateverTheThreads) {
  for (const std::size_t threads : {1, 2, 3, 8}) {
    for (const std::size_t blocks : {0, 1, 2, 5, 61}) {
      for (const std::size_t ahead : {1, 3, 16}) {
        std::vector<std::size_t> got;
        BlockPipeline<std::vector<std::size_t>>::run(
            blocks, threads, ahead,
            [&](std::size_t b, std::size_t t) {
              EXPECT_LT(t, threads);
              EXPECT_EQ(b % std::min(threads, blocks), t) << "thread t does blocks t, t + n, ...";
              unevenPause(b);
              return std::vector<std::size_t>{b * 10, b * 10 + 1};
            },
            [&](std::size_t b, std::vector<std::size_t>&& r) {
              ASSERT_EQ(r.size(), 2u);
              EXPECT_EQ(r[0], b * 10);
              got.push_back(b);
            });
        std::vector<std::size_t> want(blocks);
        for (std::size_t b = 0; b < blocks; ++b) want[b] = b;
        EXPECT_EQ(got, want) << threads << " threads, " << blocks << " blocks, " << ahead;
      }
    }
  }
}

TEST(BlockPipeline, EachThreadIndexIsOneThreadsAndNoMoreThanAheadWait) {
  constexpr std::size_t kAhead = 3;
  std::mutex mutex;
  std::map<std::size_t, std::set<std::thread::id>> owners;
  std::atomic<int> waiting{0}, most_waiting{0};
  BlockPipeline<int>::run(
      40, 4, kAhead,
      [&](std::size_t b, std::size_t t) {
        {
          std::lock_guard lock(mutex);
          owners[t].insert(std::this_thread::get_id());
        }
        unevenPause(b);
        const int now = ++waiting;
        int seen = most_waiting.load();
        while (now > seen && !most_waiting.compare_exchange_weak(seen, now)) {
        }
        return static_cast<int>(b);
      },
      [&](std::size_t, int&&) {
        --waiting;
        // A slow consumer: the threads run into the bound.
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      });
  EXPECT_EQ(owners.size(), 4u);
  for (const auto& [t, ids] : owners) EXPECT_EQ(ids.size(), 1u) << "thread index " << t;
  // A block counts as waiting from the end of its work to its consumption; a thread may finish
  // one more while the consumer holds one, hence the + 1.
  EXPECT_LE(most_waiting.load(), static_cast<int>(kAhead) + 1);
}

TEST(BlockPipeline, AFailureInWorkOrConsumeStopsEveryThreadAndReachesTheCaller) {
  for (const bool in_work : {true, false}) {
    std::atomic<std::size_t> started{0};
    std::size_t consumed = 0;
    try {
      BlockPipeline<int>::run(
          10'000, 2, 4,
          [&](std::size_t b, std::size_t) {
            ++started;
            if (in_work && b == 7) throw std::runtime_error("work failed");
            return 0;
          },
          [&](std::size_t b, int&&) {
            if (!in_work && b == 7) throw std::runtime_error("consume failed");
            ++consumed;
          });
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), in_work ? "work failed" : "consume failed");
    }
    // A failing consumer took blocks 0 .. 6; after a failing block 7, blocks before it that
    // were done may be dropped unconsumed (the run stops at once), never those after.
    if (in_work) {
      EXPECT_LE(consumed, 7u);
    } else {
      EXPECT_EQ(consumed, 7u);
    }
    EXPECT_LT(started.load(), 7u + 4u + 2u + 1u) << "blocks went on after the failure";
  }
}

}  // namespace
}  // namespace apfm
