#include "cpu_pair.h"

#include <unistd.h>

#include <array>
#include <mutex>

namespace apfm {
namespace {

// How many pinned pairs each CPU holds in this process.
struct PairCounts {
  std::mutex mutex;
  std::array<int, CPU_SETSIZE> pairs{};
};

PairCounts& counts() {
  static PairCounts c;
  return c;
}

}  // namespace

bool CpuPair::pin(pid_t child) {
  if (cpu_ >= 0 || child <= 0) return false;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return false;
  const int here = sched_getcpu();
  PairCounts& c = counts();
  const std::lock_guard<std::mutex> lock(c.mutex);
  int best = -1;
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (!CPU_ISSET(cpu, &allowed)) continue;
    const auto n = c.pairs[static_cast<std::size_t>(cpu)];
    if (best < 0 || n < c.pairs[static_cast<std::size_t>(best)] ||
        (n == c.pairs[static_cast<std::size_t>(best)] && cpu == here)) {
      best = cpu;
    }
  }
  if (best < 0) return false;
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(best, &one);
  if (sched_setaffinity(child, sizeof one, &one) != 0) return false;
  if (sched_setaffinity(0, sizeof one, &one) != 0) {
    sched_setaffinity(child, sizeof allowed, &allowed);  // keep the pair as it was
    return false;
  }
  saved_ = allowed;
  thread_ = gettid();
  cpu_ = best;
  ++c.pairs[static_cast<std::size_t>(best)];
  return true;
}

void CpuPair::release() {
  if (cpu_ < 0) return;
  sched_setaffinity(thread_, sizeof saved_, &saved_);  // fails only when the thread has gone
  PairCounts& c = counts();
  const std::lock_guard<std::mutex> lock(c.mutex);
  --c.pairs[static_cast<std::size_t>(cpu_)];
  cpu_ = -1;
  thread_ = -1;
}

}  // namespace apfm
