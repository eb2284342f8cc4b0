#include "seaforce/rt/realtime_thread.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>

namespace seaforce::rt {

namespace {
std::string describe(const char* what, int error) {
  return std::string(what) + ": " + std::strerror(error);
}

// Touches a stack region so that its pages are mapped (and, with mlockall, locked) before the
// loop runs: the loop's deepest call chain then never takes a page fault.
[[gnu::noinline]] void prefault_stack() noexcept {
  constexpr std::size_t kBytes = 256 * 1024;
  unsigned char buffer[kBytes];
  std::memset(buffer, 0, kBytes);
  // Keeps the stores: the compiler must assume the buffer is read.
  asm volatile("" : : "r"(buffer) : "memory");
}
}  // namespace

int online_cpus() noexcept {
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n < 1 ? 1 : static_cast<int>(n);
}

void lock_process_memory(RealtimeStatus& status) {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    status.memory_locked = true;
  } else {
    status.warnings.push_back(describe("mlockall failed (memory not locked)", errno));
  }
}

void unlock_process_memory(RealtimeStatus& status) noexcept {
  if (status.memory_locked) munlockall();
  status.memory_locked = false;
}

void make_current_thread_realtime(const RealtimeOptions& options, RealtimeStatus& status) {
  if (options.priority > 0) {
    sched_param param{};
    const int lo = sched_get_priority_min(SCHED_FIFO);
    const int hi = sched_get_priority_max(SCHED_FIFO);
    param.sched_priority =
        options.priority < lo ? lo : (options.priority > hi ? hi : options.priority);
    const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (error == 0) {
      status.fifo = true;
      status.priority = param.sched_priority;
    } else {
      status.warnings.push_back(describe("SCHED_FIFO refused (normal scheduling)", error));
    }
  }
  if (options.cpu != -2) {
    const int cpu = options.cpu == -1 ? online_cpus() - 1 : options.cpu;
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    const int error = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (error == 0) {
      status.affinity = true;
      status.cpu = cpu;
    } else {
      const std::string what = "CPU affinity to " + std::to_string(cpu) + " refused";
      status.warnings.push_back(describe(what.c_str(), error));
    }
  }
  prefault_stack();
}

}  // namespace seaforce::rt
