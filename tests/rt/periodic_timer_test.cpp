#include "seaforce/rt/periodic_timer.hpp"

#include <gtest/gtest.h>

#include "seaforce/rt/realtime_thread.hpp"

namespace seaforce::rt {
namespace {

constexpr std::int64_t kPeriodNs = 1'000'000;  // 1 ms

TEST(PeriodicTimer, DeadlinesFollowTheGridAndNeverWakeEarly) {
  PeriodicTimer timer(kPeriodNs);
  const std::int64_t t0 = monotonic_now_ns() + kPeriodNs;
  timer.start(t0);
  for (int k = 0; k < 20; ++k) {
    const Wakeup w = timer.wait();
    EXPECT_GE(w.lateness_ns, 0);
    EXPECT_EQ((w.deadline_ns - t0) % kPeriodNs, 0) << "deadlines stay on t0 + k T";
    EXPECT_GE(w.woke_ns, w.deadline_ns);
  }
  EXPECT_EQ(timer.next_deadline_ns() - t0,
            static_cast<std::int64_t>(20 + timer.skipped()) * kPeriodNs);
}

TEST(PeriodicTimer, AnOverrunOfSeveralPeriodsSkipsThemAndKeepsTheGrid) {
  PeriodicTimer timer(kPeriodNs);
  const std::int64_t t0 = monotonic_now_ns() + kPeriodNs;
  timer.start(t0);
  (void)timer.wait();
  sleep_until_ns(monotonic_now_ns() + 5 * kPeriodNs);  // work that takes five periods
  const Wakeup w = timer.wait();
  EXPECT_TRUE(w.overrun);
  EXPECT_GE(w.skipped, 4u) << "at least four whole periods passed";
  EXPECT_LT(w.lateness_ns, kPeriodNs) << "runs at once, less than a period late";
  EXPECT_EQ((w.deadline_ns - t0) % kPeriodNs, 0);
  EXPECT_EQ(timer.overruns(), 1u);
}

TEST(RealtimeThread, ReportsWhatItGotAndWarnsInsteadOfFailing) {
  RealtimeStatus status;
  RealtimeOptions options;
  options.priority = 0;  // keep this test thread normal
  options.cpu = -2;      // and unpinned
  make_current_thread_realtime(options, status);
  EXPECT_FALSE(status.fifo);
  EXPECT_FALSE(status.affinity);
  EXPECT_TRUE(status.warnings.empty());
  options.cpu = 100000;  // no such CPU: a warning, not an exception
  make_current_thread_realtime(options, status);
  EXPECT_FALSE(status.affinity);
  EXPECT_EQ(status.warnings.size(), 1u);
  EXPECT_GE(online_cpus(), 1);
}

}  // namespace
}  // namespace seaforce::rt
