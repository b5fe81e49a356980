#pragma once

#include <ctime>

namespace apfm::bench {

/// CPU seconds of the calling thread since construction or the last restart. Benchmarks time
/// with it: on a shared machine the wall clock also counts the turns of other processes.
class CpuStopwatch {
 public:
  CpuStopwatch() { restart(); }
  void restart() { start_ = now(); }
  double seconds() const { return now() - start_; }

 private:
  static double now() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  double start_ = 0.0;
};

}  // namespace apfm::bench
