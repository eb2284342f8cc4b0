// The metric windows of a scenario's schedule and the metrics over them: windows that start on
// reference periods, each window's metrics equal to summarize_run over it, and a window too short
// for its metrics reported as a failure instead of numbers.

#include "seaforce/sim/run_metrics.hpp"

#include <gtest/gtest.h>

#include "seaforce/sim/closed_loop.hpp"

namespace seaforce::testing {
namespace {

Scenario short_hold_release() {
  Scenario s;
  s.sim.duration = 1.0;
  s.human.schedule = HumanSchedule::kHoldRelease;
  s.human.release_time = 0.6;
  s.reference.kind = ReferenceKind::kSine;
  s.reference.frequency = 4.0;
  s.reference.start_time = 0.0;
  return s;
}

TEST(RunMetrics, HoldReleaseWindowsSkipAPeriodAfterTheStartAndAfterTheRelease) {
  const std::vector<MetricWindow> w = metric_windows(short_hold_release());
  ASSERT_EQ(w.size(), 3u);
  EXPECT_EQ(w[0].name, "whole_run");
  EXPECT_EQ(w[1].name, "before_release");
  EXPECT_DOUBLE_EQ(w[1].window.begin, 0.25);  // one 4 Hz period after the start
  EXPECT_DOUBLE_EQ(w[1].window.end, 0.6);
  EXPECT_EQ(w[2].name, "after_release");
  // The first period start at or after 0.6 + 0.25 s: 4 periods of 0.25 s.
  EXPECT_DOUBLE_EQ(w[2].window.begin, 1.0);
  EXPECT_DOUBLE_EQ(w[2].window.end, 1.0);
}

TEST(RunMetrics, EveryWindowHoldsSummarizeRunOverIt) {
  Scenario s = short_hold_release();
  s.sim.duration = 2.0;
  const SimulationResult r = simulate(s);
  const ScenarioRunMetrics m = evaluate_run_metrics(r.scenario, r.trace);
  EXPECT_TRUE(m.periodic);
  EXPECT_EQ(m.samples, r.trace.size());
  ASSERT_TRUE(m.saturated_fraction.has_value());
  ASSERT_EQ(m.windows.size(), 3u);
  RunMetricsSettings settings;
  settings.reference_frequency = 4.0;
  settings.divergence.torque_limit = s.controller.torque_limit();
  const RunSignals signals{r.trace.column("t"), r.trace.column("tau_d"), r.trace.column("tau_s"),
                           r.trace.column("tau_m"), r.trace.column("tau_contact")};
  for (const WindowMetrics& w : m.windows) {
    ASSERT_TRUE(w.metrics.has_value()) << w.window.name << ": " << w.failure;
    settings.window = w.window.window;
    const RunMetrics expected = summarize_run(signals, settings);
    EXPECT_EQ(w.metrics->error.rms, expected.error.rms) << w.window.name;
    EXPECT_EQ(w.metrics->periodic.periods, expected.periodic.periods) << w.window.name;
    EXPECT_GT(w.metrics->error.samples, 0u);
  }
  // after_release: [1.0, 2.0) holds four whole periods.
  EXPECT_EQ(m.windows[2].metrics->periodic.periods, 4u);
  EXPECT_FALSE(m.whole_run().metrics->divergence.diverged);
}

TEST(RunMetrics, AnEmptyWindowHasNoSamplesAndATraceTooShortSaysWhyInsteadOfNumbers) {
  const Scenario s = short_hold_release();  // after_release is empty: [1.0, 1.0)
  const ScenarioRunMetrics m = evaluate_run_metrics(s, simulate(s).trace);
  ASSERT_TRUE(m.windows[2].metrics.has_value());
  EXPECT_EQ(m.windows[2].metrics->error.samples, 0u);
  EXPECT_EQ(m.windows[2].metrics->periodic.periods, 0u);

  Trace one_row(1);
  EXPECT_TRUE(one_row.record(TraceRow{}));
  const ScenarioRunMetrics short_trace = evaluate_run_metrics(s, one_row);
  ASSERT_EQ(short_trace.windows.size(), 3u);
  for (const WindowMetrics& w : short_trace.windows) {
    EXPECT_FALSE(w.metrics.has_value()) << w.window.name;
    EXPECT_NE(w.failure.find("t has 1"), std::string::npos) << w.failure;
  }
  EXPECT_EQ(short_trace.saturated_fraction, 0.0);
}

TEST(RunMetrics, NonFiniteValuesAreDescribedByColumnTimeAndRow) {
  Trace trace(3);
  TraceRow row;
  for (int i = 0; i < 3; ++i) {
    row.t = 0.001 * i;
    row.tau_s = i == 2 ? kNaN : 0.5;
    EXPECT_TRUE(trace.record(row));
  }
  EXPECT_EQ(describe_non_finite(trace), "tau_s = nan at t = 0.002 s (row 2)");
  EXPECT_EQ(describe_non_finite(simulate(short_hold_release()).trace), std::nullopt);
}

}  // namespace
}  // namespace seaforce::testing
