#pragma once
/// Absolute-deadline periodic wake-ups on CLOCK_MONOTONIC: clock_nanosleep(TIMER_ABSTIME) to
/// deadline k = t0 + k T, so that sleep and work times never accumulate into drift (a relative
/// nanosleep(T) would drift by the work time every period).
///
/// Overruns: when wait() is entered after its deadline, the previous period's work overran. If
/// it is late by less than a period the loop runs at once (lateness recorded); if whole periods
/// were missed they are skipped, so the grid t0 + k T is kept and the loop never runs a burst of
/// catch-up periods, which would feed the controller samples spaced by less than T.

#include <cstdint>

namespace seaforce::rt {

/// CLOCK_MONOTONIC [ns].
[[nodiscard]] std::int64_t monotonic_now_ns() noexcept;

/// Sleeps until the absolute CLOCK_MONOTONIC time t [ns] (restarts after signals).
void sleep_until_ns(std::int64_t t) noexcept;

struct Wakeup {
  std::int64_t deadline_ns = 0;  ///< the deadline this period was scheduled for [ns]
  std::int64_t woke_ns = 0;      ///< when the thread actually ran [ns]
  std::int64_t lateness_ns = 0;  ///< woke - deadline [ns], >= 0
  bool overrun = false;          ///< the previous period's work ran past this deadline
  std::uint64_t skipped = 0;     ///< whole periods skipped before this one
};

class PeriodicTimer {
 public:
  explicit PeriodicTimer(std::int64_t period_ns) noexcept : period_ns_(period_ns) {}

  /// The first deadline [ns]; defaults to one period from now.
  void start(std::int64_t first_deadline_ns) noexcept { next_ns_ = first_deadline_ns; }
  void start() noexcept { start(monotonic_now_ns() + period_ns_); }

  /// Sleeps to the next deadline and schedules the one after.
  Wakeup wait() noexcept;

  [[nodiscard]] std::int64_t period_ns() const noexcept { return period_ns_; }
  [[nodiscard]] std::int64_t next_deadline_ns() const noexcept { return next_ns_; }
  [[nodiscard]] std::uint64_t overruns() const noexcept { return overruns_; }
  [[nodiscard]] std::uint64_t skipped() const noexcept { return skipped_; }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace seaforce::rt
