#pragma once
/// Puts the calling thread (and process memory) into real-time shape, best effort: SCHED_FIFO at
/// a priority, pinned to a CPU, memory locked with mlockall and the stack pre-faulted so that no
/// page fault happens in the loop. Each step that the system refuses (no CAP_SYS_NICE, an
/// RLIMIT_MEMLOCK too small, a container without the CPU) becomes a warning in the status, not a
/// failure: the loop still runs, with worse latency, and the report says why.

#include <string>
#include <vector>

namespace seaforce::rt {

struct RealtimeOptions {
  int priority = 80;        ///< SCHED_FIFO priority, 1..99; 0 = keep the normal scheduler
  int cpu = -1;             ///< CPU to pin to; -1 = the last online CPU; -2 = no pinning
  bool lock_memory = true;  ///< mlockall(MCL_CURRENT | MCL_FUTURE)
};

struct RealtimeStatus {
  bool fifo = false;           ///< SCHED_FIFO granted
  int priority = 0;            ///< the priority granted
  bool affinity = false;       ///< pinned
  int cpu = -1;                ///< the CPU pinned to
  bool memory_locked = false;  ///< mlockall succeeded
  std::vector<std::string> warnings;
};

/// mlockall for the whole process (current and future pages); records a warning on failure.
/// The runner calls it from its real-time thread once the logging thread exists, so that both
/// stacks are locked. unlock_process_memory() undoes it (at the end of a run inside a larger
/// program).
void lock_process_memory(RealtimeStatus& status);
void unlock_process_memory(RealtimeStatus& status) noexcept;

/// Scheduler and affinity for the calling thread, then a stack pre-fault. Not real-time itself
/// (may allocate warning text): call at the start of the real-time thread, before its loop.
void make_current_thread_realtime(const RealtimeOptions& options, RealtimeStatus& status);

/// The number of online CPUs (>= 1).
[[nodiscard]] int online_cpus() noexcept;

}  // namespace seaforce::rt
