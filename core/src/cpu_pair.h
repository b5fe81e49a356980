#pragma once

#include <sched.h>
#include <sys/types.h>

namespace apfm {

/// Puts a lock-step pair, the calling thread and a child process that answers it, on one CPU:
/// the two never run at once (each waits for the other's line), so one CPU costs nothing, while
/// waking a planner asleep on another CPU costs 15-25 us on a virtual machine. The CPU is the
/// thread's allowed one with the fewest pairs in this process (a process-wide count, so that two
/// runs in parallel take two CPUs); ties go to the CPU the thread is on. release() (or the
/// destructor) gives the thread back the affinity mask it had. Linux only; when a call fails the
/// pair just stays unpinned.
class CpuPair {
 public:
  CpuPair() = default;
  ~CpuPair() { release(); }
  CpuPair(const CpuPair&) = delete;
  CpuPair& operator=(const CpuPair&) = delete;

  /// Pins the calling thread and `child` (its main thread) to one CPU; false when it could not.
  bool pin(pid_t child);
  /// Restores the pinned thread's own mask (by its thread id, from any thread) and frees the CPU.
  void release();
  /// The CPU the pair is on, or -1.
  int cpu() const { return cpu_; }

 private:
  int cpu_ = -1;
  pid_t thread_ = -1;  ///< the pinned thread's id (gettid)
  cpu_set_t saved_{};  ///< its mask before
};

}  // namespace apfm
