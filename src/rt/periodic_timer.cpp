#include "seaforce/rt/periodic_timer.hpp"

#include <time.h>

#include <cerrno>

namespace seaforce::rt {

namespace {
constexpr std::int64_t kNsPerSecond = 1'000'000'000;
}

std::int64_t monotonic_now_ns() noexcept {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * kNsPerSecond + t.tv_nsec;
}

void sleep_until_ns(std::int64_t t) noexcept {
  const timespec deadline{static_cast<time_t>(t / kNsPerSecond),
                          static_cast<long>(t % kNsPerSecond)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
}

Wakeup PeriodicTimer::wait() noexcept {
  Wakeup w;
  const std::int64_t now = monotonic_now_ns();
  if (now > next_ns_) {
    w.overrun = true;
    ++overruns_;
    const std::int64_t missed = (now - next_ns_) / period_ns_;
    if (missed > 0) {
      next_ns_ += missed * period_ns_;
      w.skipped = static_cast<std::uint64_t>(missed);
      skipped_ += w.skipped;
    }
    // No sleep: the loop runs from `now`, and reading the clock again could put a preemption in
    // between that makes lateness exceed the period the skip just bounded it by.
    w.woke_ns = now;
  } else {
    sleep_until_ns(next_ns_);
    w.woke_ns = monotonic_now_ns();
  }
  w.deadline_ns = next_ns_;
  w.lateness_ns = w.woke_ns - w.deadline_ns;
  next_ns_ += period_ns_;
  return w;
}

}  // namespace seaforce::rt
