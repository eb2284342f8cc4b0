#include "seaforce/sim/streamed_run.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "seaforce/analysis/metrics.hpp"
#include "seaforce/core/config_error.hpp"
#include "seaforce/core/field_values.hpp"
#include "support/allocation_counter.hpp"

namespace seaforce {
namespace {

// Bit equality, with every NaN equal to every other (a NaN metric is the same answer).
void expect_same(double streamed, double stored, const char* what) {
  if (std::isnan(stored)) {
    EXPECT_TRUE(std::isnan(streamed)) << what << ": " << streamed << " against NaN";
    return;
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(streamed), std::bit_cast<std::uint64_t>(stored))
      << what << ": " << streamed << " against " << stored;
}

RunMetricsStreamSettings settings_for(const Scenario& s, std::vector<TimeWindow> windows,
                                      double frequency) {
  RunMetricsStreamSettings settings;
  settings.sample_period = s.sim.control_period();
  settings.samples = s.sim.control_steps();
  settings.windows = std::move(windows);
  settings.reference_frequency = frequency;
  settings.command_window = {0.0, s.sim.duration};
  settings.divergence.torque_limit = s.controller.torque_limit();
  return settings;
}

// The streamed metrics against the functions of analysis/metrics.hpp on the stored trace of
// the same run, every number to the last bit.
void expect_equal_to_stored_trace(const Scenario& s, const RunMetricsStreamSettings& settings,
                                  StreamedRunner& runner) {
  const StreamedRun& streamed = runner.run(s, settings);
  const SimulationResult stored = simulate(s);
  const Trace& trace = stored.trace;
  const auto t = trace.column("t");
  const auto tau_d = trace.column("tau_d");
  const auto tau_s = trace.column("tau_s");
  const auto tau_m = trace.column("tau_m");
  ASSERT_EQ(streamed.samples, trace.size());

  const StreamedMetrics& m = streamed.metrics;
  ASSERT_EQ(m.error.size(), settings.windows.size());
  for (std::size_t w = 0; w < settings.windows.size(); ++w) {
    const ErrorSummary e = error_summary(t, tau_d, tau_s, settings.windows[w]);
    EXPECT_EQ(m.error[w].samples, e.samples);
    expect_same(m.error[w].rms, e.rms, "error.rms");
    expect_same(m.error[w].max_abs, e.max_abs, "error.max_abs");
    expect_same(m.error[w].mean, e.mean, "error.mean");
    if (settings.reference_frequency > 0.0) {
      ASSERT_EQ(m.periodic.size(), settings.windows.size());
      const PeriodicErrorStatistics p = periodic_error_statistics(
          t, tau_d, tau_s, settings.reference_frequency, settings.windows[w]);
      EXPECT_EQ(m.periodic[w].periods, p.periods);
      expect_same(m.periodic[w].rms_mean, p.rms_mean, "periodic.rms_mean");
      expect_same(m.periodic[w].rms_std, p.rms_std, "periodic.rms_std");
      expect_same(m.periodic[w].max_mean, p.max_mean, "periodic.max_mean");
      expect_same(m.periodic[w].max_std, p.max_std, "periodic.max_std");
    } else {
      EXPECT_TRUE(m.periodic.empty());
    }
  }
  const ControlEffort effort = control_effort(t, tau_m, settings.command_window);
  expect_same(m.effort.rms, effort.rms, "effort.rms");
  expect_same(m.effort.max_abs, effort.max_abs, "effort.max_abs");
  ChatteringSettings chattering = settings.chattering;
  chattering.window = settings.command_window;
  const ChatteringIndex c = chattering_index(t, tau_m, chattering);
  expect_same(m.chattering.rms_above_cutoff, c.rms_above_cutoff, "chattering.rms_above_cutoff");
  expect_same(m.chattering.total_variation_rate, c.total_variation_rate,
              "chattering.total_variation_rate");
  expect_same(m.chattering.fraction_above, c.fraction_above, "chattering.fraction_above");
  const DivergenceReport d = detect_divergence(t, tau_d, tau_s, tau_m, settings.divergence);
  EXPECT_EQ(m.divergence.diverged, d.diverged);
  EXPECT_EQ(m.divergence.reason, d.reason);
  expect_same(m.divergence.time, d.time, "divergence.time");
  expect_same(m.divergence.growth_ratio, d.growth_ratio, "divergence.growth_ratio");
  expect_same(m.divergence.saturated_share, d.saturated_share, "divergence.saturated_share");
  expect_same(m.divergence.error_to_reference, d.error_to_reference,
              "divergence.error_to_reference");
  EXPECT_EQ(m.divergence.envelope, d.envelope);

  std::size_t saturated = 0;
  for (const std::uint16_t flags : trace.status()) saturated += (flags & kStatusSaturated) ? 1 : 0;
  EXPECT_EQ(streamed.saturated, saturated);
  const auto w = trace.column("w");
  if (outputs_sliding_variable(s.controller.kind())) {
    expect_same(streamed.max_abs_w, max_abs(w), "max_abs_w");
    std::size_t inside = 0;
    const double* boundary_layer = find_number(s.controller, "boundary_layer");
    for (const double x : w) {
      inside += boundary_layer != nullptr && std::abs(x) <= *boundary_layer ? 1 : 0;
    }
    EXPECT_EQ(streamed.inside_boundary, inside);
  } else {
    EXPECT_TRUE(std::isnan(streamed.max_abs_w));
  }
  const auto bad = trace.first_non_finite();
  ASSERT_EQ(streamed.first_non_finite.has_value(), bad.has_value());
  if (bad) {
    EXPECT_EQ(streamed.first_non_finite->row, bad->row);
    EXPECT_EQ(streamed.first_non_finite->column, bad->column);
  }
}

Scenario ism_tracking() {
  Scenario s;  // Table 1 plant, 4 Hz 0.2 Nm sine, hand held until 1.4 s
  s.controller.set_kind(ControllerKind::kIsm);
  s.sim.duration = 2.0;
  return s;
}

TEST(StreamedRun, EqualsTheStoredTraceMetricsForHoldReleaseTracking) {
  const Scenario s = ism_tracking();
  // Windows as `seaforce simulate` cuts them, plus one that starts and ends between samples
  // and between reference periods.
  const RunMetricsStreamSettings settings =
      settings_for(s, {{0.0, 2.0}, {0.25, 1.4}, {1.75, 2.0}, {0.1234567, 1.87654}}, 4.0);
  StreamedRunner runner;
  expect_equal_to_stored_trace(s, settings, runner);
}

TEST(StreamedRun, ReusedRunnerGivesEachScenarioItsOwnMetrics) {
  // One runner, several plants and controllers in a row: nothing of a run leaks into the next.
  StreamedRunner runner;
  for (const ControllerKind kind : {ControllerKind::kIla, ControllerKind::kPid,
                                    ControllerKind::kAdaptive, ControllerKind::kIsm}) {
    Scenario s = ism_tracking();
    s.controller.set_kind(kind);
    s.plant.spring_stiffness *= kind == ControllerKind::kPid ? 1.05 : 0.97;
    s.sim.duration = 1.0;
    s.human.release_time = 0.6;
    expect_equal_to_stored_trace(s, settings_for(s, {{0.0, 1.0}, {0.25, 0.6}}, 4.0), runner);
  }
}

TEST(StreamedRun, EqualsTheStoredTraceMetricsWithoutPeriodicStatistics) {
  Scenario s = ism_tracking();
  s.reference.kind = ReferenceKind::kStep;
  s.human.schedule = HumanSchedule::kHeld;
  s.sim.duration = 1.0;
  StreamedRunner runner;
  expect_equal_to_stored_trace(s, settings_for(s, {{0.0, 1.0}, {0.1, 1.0}}, 0.0), runner);
}

TEST(StreamedRun, FindsTheSameDivergenceAsTheTrace) {
  // A switching gain far beyond the torque limit with a huge reference: the loop saturates
  // and loses the reference, and the metrics must say so exactly as the stored trace does.
  Scenario s = ism_tracking();
  s.reference.amplitude = 50.0;
  s.controller.torque_limit() = 0.2;
  s.sim.duration = 1.0;
  s.human.release_time = 0.5;
  const RunMetricsStreamSettings settings = settings_for(s, {{0.0, 1.0}}, 4.0);
  StreamedRunner runner;
  expect_equal_to_stored_trace(s, settings, runner);
  EXPECT_TRUE(runner.run(s, settings).metrics.divergence.diverged);
}

TEST(StreamedRun, RefusesSettingsForAnotherTimeGrid) {
  const Scenario s = ism_tracking();
  RunMetricsStreamSettings settings = settings_for(s, {{0.0, 2.0}}, 4.0);
  settings.samples += 1;
  StreamedRunner runner;
  EXPECT_THROW((void)runner.run(s, settings), ConfigError);
}

TEST(RunMetricsStream, ThrowsWhenTheRunDoesNotFillTheGrid) {
  RunMetricsStreamSettings settings;
  settings.sample_period = 0.01;
  settings.samples = 10;
  settings.windows = {{0.0, 0.1}};
  RunMetricsStream stream(settings);
  for (int i = 0; i < 9; ++i) stream.add(0.01 * i, 0.0, 0.0, 0.0);
  EXPECT_THROW((void)stream.finish(), ConfigError);
  stream.reset();
  for (int i = 0; i < 10; ++i) stream.add(0.01 * i + 1e-4, 0.0, 0.0, 0.0);  // off the grid
  EXPECT_THROW((void)stream.finish(), ConfigError);
  stream.reset();
  for (int i = 0; i < 10; ++i) stream.add(static_cast<double>(i) * 0.01, 0.0, 0.1, 0.0);
  const StreamedMetrics m = stream.finish();
  EXPECT_DOUBLE_EQ(m.error[0].rms, 0.1);
  EXPECT_EQ(m.error[0].samples, 10u);
}

TEST(RunMetricsStream, AddsAWholeRunWithoutAllocating) {
  // 5 s at 3 kHz with divergence envelopes of 0.25 s: every buffer is sized at construction.
  RunMetricsStreamSettings settings;
  settings.sample_period = 1.0 / 3000.0;
  settings.samples = 15000;
  settings.windows = {{0.0, 5.0}, {0.25, 1.4}, {1.75, 5.0}};
  settings.reference_frequency = 4.0;
  settings.command_window = {0.0, 5.0};
  RunMetricsStream stream(settings);
  for (int run = 0; run < 2; ++run) {
    stream.reset();
    testing::AllocationCounter counter;
    for (std::size_t i = 0; i < settings.samples; ++i) {
      const double t = static_cast<double>(i) * settings.sample_period;
      stream.add(t, 0.2 * std::sin(8.0 * kPi * t), 0.19 * std::sin(8.0 * kPi * t), 0.1);
    }
    EXPECT_EQ(counter.allocations(), 0u) << "run " << run;
    EXPECT_EQ(stream.finish().periodic[0].periods, 20u);
  }
}

}  // namespace
}  // namespace seaforce
