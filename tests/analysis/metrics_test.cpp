#include "seaforce/analysis/metrics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

constexpr double kRate = 3000.0;  // the prototype's loop rate [Hz]

std::vector<double> times(double duration, double rate = kRate) {
  std::vector<double> t(static_cast<std::size_t>(std::llround(duration * rate)));
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / rate;
  return t;
}

std::vector<double> sample(const std::vector<double>& t, const std::function<double(double)>& f) {
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = f(t[i]);
  return y;
}

double sine(double amplitude, double frequency, double t, double phase = 0.0) {
  return amplitude * std::sin(2.0 * kPi * frequency * t + phase);
}

TEST(Metrics, SineErrorGivesRmsOverRootTwoAndMaxAmplitudeInEveryPeriod) {
  const double amplitude = 0.01;
  const auto t = times(3.0);
  const auto tau_d = sample(t, [](double x) { return sine(0.2, 4.0, x); });
  const auto tau_s =
      sample(t, [&](double x) { return sine(0.2, 4.0, x) + sine(amplitude, 4.0, x, 0.3); });
  const PeriodicErrorStatistics s = periodic_error_statistics(t, tau_d, tau_s, 4.0);
  ASSERT_EQ(s.periods, 12u);
  for (std::size_t k = 0; k < s.periods; ++k) {
    EXPECT_NEAR(s.period_start[k], 0.25 * static_cast<double>(k), 1e-12);
    EXPECT_NEAR(s.rms[k], amplitude / std::sqrt(2.0), 1e-12);
    // 750 samples per period: the sampled peak is within cos(pi/750) of the amplitude.
    EXPECT_NEAR(s.max_abs[k], amplitude, amplitude * (1.0 - std::cos(kPi / 750.0)));
  }
  EXPECT_NEAR(s.rms_mean, amplitude / std::sqrt(2.0), 1e-12);
  EXPECT_LT(s.rms_std, 1e-12);
  EXPECT_NEAR(s.max_mean, amplitude, 1e-4 * amplitude);

  const ErrorSummary whole = error_summary(t, tau_d, tau_s);
  EXPECT_EQ(whole.samples, t.size());
  EXPECT_NEAR(whole.rms, amplitude / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(whole.mean, 0.0, 1e-12);
}

TEST(Metrics, ConstantOffsetIsItsOwnRmsMaxAndMean) {
  const auto t = times(1.0);
  const auto tau_d = sample(t, [](double x) { return sine(0.2, 4.0, x); });
  const auto tau_s = sample(t, [](double x) { return sine(0.2, 4.0, x) - 0.03; });
  const ErrorSummary e = error_summary(t, tau_d, tau_s);
  EXPECT_NEAR(e.rms, 0.03, 1e-14);
  EXPECT_NEAR(e.max_abs, 0.03, 1e-14);
  EXPECT_NEAR(e.mean, -0.03, 1e-14);
  const PeriodicErrorStatistics s = periodic_error_statistics(t, tau_d, tau_s, 4.0);
  EXPECT_EQ(s.periods, 4u);
  EXPECT_NEAR(s.rms_mean, 0.03, 1e-14);
  EXPECT_NEAR(s.max_mean, 0.03, 1e-14);
}

TEST(Metrics, OnlyWholePeriodsInsideTheWindowCount) {
  const auto t = times(3.0);
  const std::vector<double> zero(t.size(), 0.0);
  EXPECT_EQ(periodic_error_statistics(t, zero, zero, 4.0, {0.0, 2.9}).periods, 11u);
  const PeriodicErrorStatistics shifted = periodic_error_statistics(t, zero, zero, 4.0, {0.1, 3.0});
  EXPECT_EQ(shifted.periods, 11u);
  EXPECT_NEAR(shifted.period_start.front(), 0.1, 1e-15);
  EXPECT_EQ(periodic_error_statistics(t, zero, zero, 4.0, {1.0, 1.2}).periods, 0u);
  EXPECT_TRUE(std::isnan(periodic_error_statistics(t, zero, zero, 4.0, {1.0, 1.2}).rms_mean));
}

TEST(Metrics, StatisticsAcrossPeriodsUseTheSampleStandardDeviation) {
  // Period k carries an error sine of amplitude A_k.
  const std::vector<double> amplitude{0.010, 0.014, 0.008, 0.012};
  const auto t = times(1.0);
  const std::vector<double> tau_d(t.size(), 0.0);
  const auto tau_s = sample(t, [&](double x) {
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(x * 4.0 + 1e-9), 3);
    return sine(amplitude[k], 4.0, x);
  });
  const PeriodicErrorStatistics s = periodic_error_statistics(t, tau_d, tau_s, 4.0);
  ASSERT_EQ(s.periods, 4u);
  const double mean = (0.010 + 0.014 + 0.008 + 0.012) / 4.0;
  double squares = 0.0;
  for (double a : amplitude) squares += (a - mean) * (a - mean);
  const double std = std::sqrt(squares / 3.0);
  EXPECT_NEAR(s.rms_mean, mean / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.rms_std, std / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.max_std, std, 1e-6);
}

TEST(Metrics, ExponentialStepHasTheAnalyticReachingAndRiseTimes) {
  const double tau = 0.02;
  const double step_time = 0.1;
  const double amplitude = 0.5;
  const auto t = times(0.6);
  const auto tau_d = sample(t, [&](double x) { return x >= step_time - 1e-12 ? amplitude : 0.0; });
  const auto tau_s = sample(t, [&](double x) {
    return x >= step_time ? amplitude * (1.0 - std::exp(-(x - step_time) / tau)) : 0.0;
  });
  StepMetricsSettings settings;
  settings.step_time = step_time;
  const StepMetrics m = step_metrics(t, tau_d, tau_s, settings);
  EXPECT_DOUBLE_EQ(m.initial, 0.0);
  EXPECT_DOUBLE_EQ(m.final, amplitude);
  // Linear interpolation of an exponential: error below dt^2 / (8 tau), 1e-6 s here.
  EXPECT_NEAR(m.reaching_time, tau * std::log(20.0), 2e-6);
  EXPECT_NEAR(m.rise_time, tau * std::log(9.0), 2e-6);
  EXPECT_EQ(m.overshoot, 0.0);

  settings.band = 0.02;
  EXPECT_NEAR(step_metrics(t, tau_d, tau_s, settings).reaching_time, tau * std::log(50.0), 2e-6);
}

TEST(Metrics, UnderdampedStepOvershootMatchesTheSecondOrderFormula) {
  const double zeta = 0.5;
  const double omega = 50.4;  // 8 Hz
  const double damped = omega * std::sqrt(1.0 - zeta * zeta);
  const auto t = times(1.0);
  const auto tau_d = sample(t, [](double x) { return x >= 0.2 - 1e-12 ? -1.0 : 0.0; });
  const auto tau_s = sample(t, [&](double x) {
    if (x < 0.2) return 0.0;
    const double u = x - 0.2;
    return -(1.0 - std::exp(-zeta * omega * u) *
                       (std::cos(damped * u) +
                        zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(damped * u)));
  });
  StepMetricsSettings settings;
  settings.step_time = 0.2;
  const StepMetrics m = step_metrics(t, tau_d, tau_s, settings);
  EXPECT_DOUBLE_EQ(m.amplitude, -1.0);
  EXPECT_NEAR(m.overshoot, std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta)), 1e-5);
  EXPECT_NEAR(m.peak_time, kPi / damped, 1.0 / kRate);
  EXPECT_GT(m.reaching_time, 0.0);
}

TEST(Metrics, AResponseThatNeverSettlesHasNoReachingTime) {
  const auto t = times(0.5);
  const auto tau_d = sample(t, [](double x) { return x >= 0.1 - 1e-12 ? 1.0 : 0.0; });
  const auto tau_s = sample(t, [](double x) { return x >= 0.1 ? 0.5 : 0.0; });
  StepMetricsSettings settings;
  settings.step_time = 0.1;
  const StepMetrics m = step_metrics(t, tau_d, tau_s, settings);
  EXPECT_TRUE(std::isnan(m.reaching_time));
  EXPECT_TRUE(std::isnan(m.rise_time));  // 90 % never reached
}

TEST(Metrics, SineFitRecoversAmplitudeRatioAndPhaseOverWholePeriods) {
  const double omega_phase = -0.4;
  const auto t = times(2.0);
  const auto tau_d = sample(t, [](double x) { return sine(0.2, 4.0, x); });
  // A third harmonic and an offset: orthogonal to the fit over whole periods.
  const auto tau_s = sample(t, [&](double x) {
    return sine(0.15, 4.0, x, omega_phase) + 0.01 + sine(0.02, 12.0, x, 1.0);
  });
  const TrackingResponse r = tracking_response(t, tau_d, tau_s, 4.0, {0.37, 1.95});
  EXPECT_EQ(r.response.periods, 6u);
  EXPECT_NEAR(r.amplitude_ratio, 0.75, 1e-9);
  EXPECT_NEAR(r.phase, omega_phase, 1e-9);
  EXPECT_NEAR(r.response.offset, 0.01, 1e-9);
  EXPECT_NEAR(r.reference.phase, 0.0, 1e-9);  // phases refer to t = 0
  EXPECT_NEAR(r.response.residual_rms, 0.02 / std::sqrt(2.0), 1e-9);
}

TEST(Metrics, ChatteringPowerSplitsAtTheCutOff) {
  const auto t = times(2.0);
  const double low = 0.3;
  const double high = 0.02;
  const auto slow = sample(t, [&](double x) { return sine(low, 4.0, x); });
  const auto both = sample(t, [&](double x) { return sine(low, 4.0, x) + sine(high, 300.0, x); });
  const auto fast = sample(t, [&](double x) { return sine(high, 300.0, x); });

  const ChatteringIndex c = chattering_index(t, both);
  EXPECT_NEAR(c.sample_rate, kRate, 1e-6);
  EXPECT_NEAR(c.power_above_cutoff, high * high / 2.0, 1e-3 * high * high / 2.0);
  // The linear detrend takes 12 / (2 pi f T)^2 = 0.5 % of the slow sine's power with it.
  EXPECT_NEAR(c.total_power, (low * low + high * high) / 2.0, 1e-2 * low * low / 2.0);
  EXPECT_NEAR(c.fraction_above, high * high / (low * low + high * high), 1e-3);
  EXPECT_NEAR(c.rms_above_cutoff, high / std::sqrt(2.0), 1e-3 * high);
  EXPECT_LT(chattering_index(t, slow).fraction_above, 1e-6);
  EXPECT_GT(chattering_index(t, fast).fraction_above, 0.999);

  // Without a taper a whole number of cycles needs no leakage correction; the offset is
  // removed by the detrend. (With the slow sine present, the ramp the detrend subtracts would
  // leak into high frequencies through the window's edges: hence the Hann default.)
  ChatteringSettings rectangular;
  rectangular.taper = SpectralWindow::kRectangular;
  const auto offset_fast = sample(t, [&](double x) { return 0.1 + sine(high, 300.0, x); });
  const ChatteringIndex r = chattering_index(t, offset_fast, rectangular);
  EXPECT_NEAR(r.power_above_cutoff, high * high / 2.0, 1e-5 * high * high / 2.0);
  EXPECT_GT(r.fraction_above, 1.0 - 1e-5);
}

TEST(Metrics, DetrendingKeepsARampOutOfTheChatteringPower) {
  const auto t = times(1.0);
  const auto x = sample(t, [](double s) { return 0.5 + 2.0 * s + sine(0.01, 200.0, s); });
  const ChatteringIndex c = chattering_index(t, x);
  EXPECT_NEAR(c.power_above_cutoff, 0.01 * 0.01 / 2.0, 2e-2 * 0.01 * 0.01 / 2.0);
}

TEST(Metrics, TotalVariationOfASineIsFourAmplitudesPerCycle) {
  std::vector<double> t = times(2.0);
  t.push_back(2.0);  // 8 whole cycles, end points included
  const auto x = sample(t, [](double s) { return sine(0.3, 4.0, s); });
  const double expected = 4.0 * 0.3 * 4.0;  // [Nm/s]
  EXPECT_NEAR(chattering_index(t, x).total_variation_rate, expected, 1e-4 * expected);
}

TEST(Metrics, ChatteringNeedsUniformSampling) {
  std::vector<double> t = times(0.1);
  t[10] += 0.3 / kRate;
  const std::vector<double> x(t.size(), 0.0);
  EXPECT_THROW((void)chattering_index(t, x), ConfigError);
}

TEST(Metrics, ContactImpactsAreSeparatedByZeroIntervals) {
  const auto t = times(1.0);
  const std::vector<double> peaks{1.0, 3.0, 2.0};
  const auto contact = sample(t, [&](double x) {
    // Half-sine pulses of 50 ms starting at 0.1, 0.4 and 0.7 s.
    for (std::size_t k = 0; k < peaks.size(); ++k) {
      const double start = 0.1 + 0.3 * static_cast<double>(k);
      if (x > start && x < start + 0.05) return -peaks[k] * std::sin(kPi * (x - start) / 0.05);
    }
    return 0.0;
  });
  const ContactPeaks c = contact_peaks(t, contact);
  ASSERT_EQ(c.impacts.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(c.impacts[k].peak, peaks[k], 1e-5) << k;
    EXPECT_NEAR(c.impacts[k].peak_time, 0.1 + 0.3 * static_cast<double>(k) + 0.025, 1.0 / kRate);
    EXPECT_LT(c.impacts[k].start_time, c.impacts[k].peak_time);
    EXPECT_GT(c.impacts[k].end_time, c.impacts[k].peak_time);
  }
  EXPECT_NEAR(c.peak, 3.0, 1e-5);
  EXPECT_NEAR(c.peak_time, 0.425, 1.0 / kRate);
  EXPECT_EQ(contact_peaks(t, contact, 0.0, {0.3, 0.6}).impacts.size(), 1u);
  EXPECT_EQ(contact_peaks(t, std::vector<double>(t.size(), 0.0)).impacts.size(), 0u);
}

TEST(Metrics, ControlEffortOfASineCommand) {
  const auto t = times(1.0);
  const auto tau_m = sample(t, [](double x) { return sine(0.8, 4.0, x); });
  const ControlEffort e = control_effort(t, tau_m);
  EXPECT_NEAR(e.rms, 0.8 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(e.max_abs, 0.8, 1e-5);
}

TEST(Metrics, DivergenceIsDetectedByItsFirstSymptom) {
  const auto t = times(3.0);
  const std::vector<double> zero(t.size(), 0.0);
  auto tau_s = sample(t, [](double x) { return sine(0.01, 4.0, x); });

  EXPECT_FALSE(detect_divergence(t, zero, tau_s, zero).diverged);

  auto with_nan = tau_s;
  with_nan[4500] = std::nan("");
  const DivergenceReport nan_report = detect_divergence(t, zero, with_nan, zero);
  EXPECT_TRUE(nan_report.diverged);
  EXPECT_EQ(nan_report.reason, DivergenceReason::kNonFinite);
  EXPECT_DOUBLE_EQ(nan_report.time, t[4500]);

  auto with_spike = tau_s;
  with_spike[3000] = 6.0;
  const DivergenceReport spike = detect_divergence(t, zero, with_spike, zero);
  EXPECT_EQ(spike.reason, DivergenceReason::kErrorBound);
  EXPECT_DOUBLE_EQ(spike.time, t[3000]);

  // An oscillation growing as exp(3 t): 1e-3 Nm at the start, 8 mNm after 0.7 s, 8 Nm at 3 s.
  const auto growing =
      sample(t, [](double x) { return 1e-3 * std::exp(3.0 * x) * std::sin(2.0 * kPi * 10.0 * x); });
  const DivergenceReport g = detect_divergence(t, zero, growing, zero);
  EXPECT_TRUE(g.diverged);
  EXPECT_EQ(g.reason, DivergenceReason::kEnvelopeGrowth);
  EXPECT_GT(g.time, 0.5);
  EXPECT_LT(g.time, 1.5);
  EXPECT_EQ(g.envelope.size(), 12u);

  // A decaying transient is not divergence, nor is a steady error above the floor.
  const auto decaying =
      sample(t, [](double x) { return 0.5 * std::exp(-5.0 * x) * std::sin(2.0 * kPi * 10.0 * x); });
  EXPECT_FALSE(detect_divergence(t, zero, decaying, zero).diverged);
  EXPECT_LT(detect_divergence(t, zero, tau_s, zero).growth_ratio, 1.5);
}

// The super-twisting run that the old rule flagged (docs/tuning.md): a small error creeping up
// while the hand holds the link, a jump to ~37x the envelope floor when it lets go at 1.32 s,
// then decay back to the small error. The same jump that does not decay is divergence.
TEST(Metrics, AReleaseTransientThatDecaysIsNotDivergence) {
  const auto t = times(3.0);
  const std::vector<double> zero(t.size(), 0.0);
  const auto held = [](double x) {
    return 1.2e-3 * (1.0 + 0.01 * x) * std::sin(2.0 * kPi * 8.0 * x);
  };
  const auto transient = sample(t, [&](double x) {
    const double jump = x < 1.32 ? 0.0 : 0.037 * std::exp(-12.0 * (x - 1.32));
    return held(x) + jump * std::sin(2.0 * kPi * 30.0 * x);
  });
  const DivergenceReport decays = detect_divergence(t, zero, transient, zero);
  EXPECT_FALSE(decays.diverged) << "reason " << to_string(decays.reason) << " at " << decays.time;
  EXPECT_GT(*std::max_element(decays.envelope.begin(), decays.envelope.end()), 0.03);

  const auto stays = sample(t, [&](double x) {
    return held(x) + (x < 1.32 ? 0.0 : 0.037 * std::sin(2.0 * kPi * 30.0 * x));
  });
  const DivergenceReport lost = detect_divergence(t, zero, stays, zero);
  EXPECT_TRUE(lost.diverged);
  EXPECT_EQ(lost.reason, DivergenceReason::kEnvelopeGrowth);
  EXPECT_DOUBLE_EQ(lost.time, 1.5);
}

TEST(Metrics, SummaryCombinesTheMetricsOfARun) {
  const auto t = times(2.0);
  const auto tau_d = sample(t, [](double x) { return sine(0.2, 4.0, x); });
  const auto tau_s = sample(t, [](double x) { return sine(0.19, 4.0, x, -0.1); });
  const auto tau_m = sample(t, [](double x) { return sine(0.5, 4.0, x) + sine(0.01, 400.0, x); });
  RunSignals signals{t, tau_d, tau_s, tau_m, {}};
  RunMetricsSettings settings;
  settings.window = {0.5, 2.0};
  const RunMetrics m = summarize_run(signals, settings);
  EXPECT_EQ(m.periodic.periods, 6u);
  EXPECT_NEAR(m.tracking.amplitude_ratio, 0.95, 1e-9);
  EXPECT_NEAR(m.tracking.phase, -0.1, 1e-9);
  EXPECT_NEAR(m.chattering.power_above_cutoff, 0.01 * 0.01 / 2.0, 1e-2 * 0.01 * 0.01 / 2.0);
  EXPECT_NEAR(m.effort.max_abs, 0.5, 0.011);
  EXPECT_EQ(m.contact.impacts.size(), 0u);
  EXPECT_FALSE(m.divergence.diverged);
  EXPECT_EQ(m.error.samples, 4500u);
}

TEST(Metrics, MismatchedOrUnorderedSignalsAreRejected) {
  const auto t = times(0.1);
  const std::vector<double> shorter(t.size() - 1, 0.0);
  const std::vector<double> same(t.size(), 0.0);
  try {
    (void)error_summary(t, same, shorter);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("tau_s"), std::string::npos) << e.what();
  }
  std::vector<double> backwards = t;
  std::swap(backwards[3], backwards[4]);
  EXPECT_THROW((void)error_summary(backwards, same, same), ConfigError);
  EXPECT_THROW((void)periodic_error_statistics(t, same, same, 0.0), ConfigError);
}

}  // namespace
}  // namespace seaforce
