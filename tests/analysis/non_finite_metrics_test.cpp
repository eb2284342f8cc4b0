// Metrics never hide a NaN, and a loop lost in saturation is judged diverged.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "seaforce/analysis/metrics.hpp"

namespace seaforce {
namespace {

constexpr double kRate = 3000.0;  // [Hz]

std::vector<double> times(double duration) {
  std::vector<double> t(static_cast<std::size_t>(std::llround(duration * kRate)));
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / kRate;
  return t;
}

std::vector<double> sine(const std::vector<double>& t, double amplitude, double frequency,
                         double phase = 0.0) {
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    y[i] = amplitude * std::sin(2.0 * kPi * frequency * t[i] + phase);
  }
  return y;
}

TEST(NonFiniteMetrics, MaxAbsPropagatesNaNWhereverItIs) {
  for (const std::size_t at : {std::size_t{0}, std::size_t{3}, std::size_t{5}}) {
    std::vector<double> x = {0.1, -0.4, 0.2, 0.3, -0.2, 0.05};
    x[at] = kNaN;
    EXPECT_TRUE(std::isnan(max_abs(x))) << "NaN at " << at;
  }
  EXPECT_EQ(max_abs(std::vector<double>{0.1, -0.4}), 0.4);
  EXPECT_EQ(max_abs(std::vector<double>{0.1, -kInf}), kInf);
}

TEST(NonFiniteMetrics, ErrorSummaryAndPerPeriodStatisticsPropagateNaN) {
  const auto t = times(1.0);
  const auto tau_d = sine(t, 0.2, 4.0);
  auto tau_s = sine(t, 0.2, 4.0, 0.1);
  tau_s[1000] = kNaN;  // in the fourth period (t = 0.333 s)
  const ErrorSummary e = error_summary(t, tau_d, tau_s);
  EXPECT_TRUE(std::isnan(e.max_abs));
  EXPECT_TRUE(std::isnan(e.rms));
  const PeriodicErrorStatistics p = periodic_error_statistics(t, tau_d, tau_s, 4.0);
  ASSERT_EQ(p.periods, 4u);
  EXPECT_TRUE(std::isfinite(p.max_abs[0]));
  EXPECT_TRUE(std::isnan(p.max_abs[1]));
  EXPECT_TRUE(std::isnan(p.rms[1]));
  EXPECT_TRUE(std::isnan(p.max_mean));
  EXPECT_TRUE(std::isnan(p.max_std));
  EXPECT_TRUE(std::isnan(p.rms_mean));
}

TEST(NonFiniteMetrics, ChatteringOfANaNCommandIsNaNNotZero) {
  const auto t = times(1.0);
  auto tau_m = sine(t, 0.5, 100.0);
  tau_m[10] = kNaN;
  const ChatteringIndex c = chattering_index(t, tau_m);
  EXPECT_TRUE(std::isnan(c.fraction_above));
  EXPECT_TRUE(std::isnan(c.rms_above_cutoff));
}

// A loop that oscillates in saturation: the command bangs between the limits, the spring torque
// swings at 1.5 Nm against a 0.2 Nm reference. |e| stays below the 5 Nm bound and the
// envelope does not grow: only the saturation test sees that the reference is lost.
struct SaturatedLoop {
  std::vector<double> t = times(3.0);
  std::vector<double> tau_d = sine(t, 0.2, 4.0);
  std::vector<double> tau_s = sine(t, 1.5, 7.0);
  std::vector<double> tau_m;
  SaturatedLoop() {
    for (const double s : tau_s) tau_m.push_back(s > 0.0 ? -2.0 : 2.0);
  }
};

TEST(NonFiniteMetrics, ASaturatedOscillationIsDivergence) {
  const SaturatedLoop loop;
  DivergenceSettings settings;
  const DivergenceReport blind = detect_divergence(loop.t, loop.tau_d, loop.tau_s, loop.tau_m);
  EXPECT_FALSE(blind.diverged);  // without the torque limit the test is off
  settings.torque_limit = 2.0;
  const DivergenceReport r =
      detect_divergence(loop.t, loop.tau_d, loop.tau_s, loop.tau_m, settings);
  EXPECT_TRUE(r.diverged);
  EXPECT_EQ(r.reason, DivergenceReason::kSaturatedOscillation);
  EXPECT_STREQ(to_string(r.reason), "saturated_oscillation");
  EXPECT_DOUBLE_EQ(r.saturated_share, 1.0);
  // RMS e / RMS tau_d of two sines of different frequency: sqrt(1.5^2 + 0.2^2) / 0.2.
  EXPECT_NEAR(r.error_to_reference, std::sqrt(1.5 * 1.5 + 0.2 * 0.2) / 0.2, 0.01);
}

TEST(NonFiniteMetrics, SaturationAloneOrErrorAloneIsNotDivergence) {
  DivergenceSettings settings;
  settings.torque_limit = 2.0;
  // Tracking well while the command is pinned (e.g. pushing against a stiff human).
  SaturatedLoop pinned;
  pinned.tau_s = sine(pinned.t, 0.2, 4.0, 0.05);
  EXPECT_FALSE(
      detect_divergence(pinned.t, pinned.tau_d, pinned.tau_s, pinned.tau_m, settings).diverged);
  // A large error with the command mostly inside the limit: poor, not lost.
  SaturatedLoop unsaturated;
  for (std::size_t i = 0; i < unsaturated.tau_m.size(); ++i) {
    if (i % 3 != 0) unsaturated.tau_m[i] = 1.0;  // a third of the samples at the limit
  }
  const DivergenceReport r = detect_divergence(unsaturated.t, unsaturated.tau_d, unsaturated.tau_s,
                                               unsaturated.tau_m, settings);
  EXPECT_FALSE(r.diverged);
  EXPECT_NEAR(r.saturated_share, 1.0 / 3.0, 1e-3);
}

}  // namespace
}  // namespace seaforce
