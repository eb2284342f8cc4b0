// A sweep run's summary computed while it runs (sim/streamed_run.hpp) equals the summary of its
// stored trace, every metric to the last bit, for each kind of schedule, reference and
// controller that changes which metrics a row has.

#include <gtest/gtest.h>

#include <vector>

#include "seaforce/sim/closed_loop.hpp"
#include "seaforce/sim/streamed_run.hpp"
#include "seaforce/sweep/run_summary.hpp"
#include "sweep/sweep_test_support.hpp"

namespace seaforce::testing {
namespace {

void expect_streamed_equals_stored(const Scenario& s, StreamedRunner& runner) {
  const SimulationResult stored = simulate(s);
  const RunSummary expected = summarize_for_sweep(s, stored.trace);
  const RunSummary streamed = summarize_for_sweep(s, runner.run(s, sweep_stream_settings(s)));
  ASSERT_EQ(streamed.values.size(), summary_metric_names(s).size());
  ASSERT_EQ(streamed.values.size(), expected.values.size());
  for (std::size_t m = 0; m < expected.values.size(); ++m) {
    EXPECT_TRUE(same_bits(streamed.values[m], expected.values[m]))
        << summary_metric_names(s)[m] << ": streamed " << streamed.values[m] << ", stored "
        << expected.values[m];
  }
  EXPECT_EQ(streamed.defined, expected.defined);
  EXPECT_EQ(streamed.diverged, expected.diverged);
  EXPECT_EQ(streamed.divergence_reason, expected.divergence_reason);
  EXPECT_TRUE(same_bits(streamed.divergence_time, expected.divergence_time));
  EXPECT_EQ(streamed.non_finite, expected.non_finite);
}

Scenario short_run(ControllerKind kind) {
  Scenario s;
  s.controller.set_kind(kind);
  s.sim.duration = 0.6;
  s.human.release_time = 0.3;
  s.reference.frequency = 10.0;
  return s;
}

TEST(StreamedSummary, EqualsTheStoredTraceSummaryForEveryController) {
  StreamedRunner runner;  // one runner for all, as a sweep thread uses it
  for (const ControllerKind kind :
       {ControllerKind::kSm, ControllerKind::kIsm, ControllerKind::kIla, ControllerKind::kIlar,
        ControllerKind::kStw, ControllerKind::kPid, ControllerKind::kPd,
        ControllerKind::kAdaptive}) {
    SCOPED_TRACE(static_cast<int>(kind));
    expect_streamed_equals_stored(short_run(kind), runner);
  }
}

TEST(StreamedSummary, EqualsTheStoredTraceSummaryForEverySchedule) {
  StreamedRunner runner;
  for (const HumanSchedule schedule :
       {HumanSchedule::kHoldRelease, HumanSchedule::kHeld, HumanSchedule::kFree}) {
    Scenario s = short_run(ControllerKind::kIla);
    s.human.schedule = schedule;
    expect_streamed_equals_stored(s, runner);
  }
}

TEST(StreamedSummary, EqualsTheStoredTraceSummaryWithoutAPeriodicReference) {
  StreamedRunner runner;
  for (const ReferenceKind kind : {ReferenceKind::kStep, ReferenceKind::kChirp}) {
    Scenario s = short_run(ControllerKind::kIsm);
    s.reference.kind = kind;
    s.reference.start_time = 0.05;
    expect_streamed_equals_stored(s, runner);
  }
}

TEST(StreamedSummary, EqualsTheStoredTraceSummaryOfADivergedRun) {
  // A reference far beyond a small torque limit: the loop saturates and loses the reference.
  Scenario s = short_run(ControllerKind::kIsm);
  s.reference.amplitude = 50.0;
  s.controller.torque_limit() = 0.2;
  StreamedRunner runner;
  expect_streamed_equals_stored(s, runner);
  EXPECT_TRUE(summarize_for_sweep(s, runner.run(s, sweep_stream_settings(s))).diverged);
}

TEST(StreamedSummary, SweepRowsAreThoseOfTheStoredTraces) {
  // run_sweep_run streams; its rows must be the stored-trace summaries of the plan's scenarios.
  const SweepPlan plan(ScenarioBuilder{}, monte_carlo_spec());
  for (std::size_t run = 0; run < plan.runs(); run += 5) {
    const Scenario s = plan.scenario(run);
    const SimulationResult stored = simulate(s);
    const RunSummary expected = summarize_for_sweep(s, stored.trace);
    const SweepRow row = run_sweep_run(plan, run);
    ASSERT_EQ(row.summary.values.size(), expected.values.size());
    for (std::size_t m = 0; m < expected.values.size(); ++m) {
      EXPECT_TRUE(same_bits(row.summary.values[m], expected.values[m])) << run << " metric " << m;
    }
  }
}

}  // namespace
}  // namespace seaforce::testing
