#include "seaforce/sim/pulse_timing_velocity_estimator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

constexpr double kPeriod = 1.0 / 3000.0;

/// Feeds angle(t) at every sub-step and returns the estimate at every control sample.
std::vector<double> run(PulseTimingVelocityEstimator& estimator,
                        const std::function<double(double)>& angle, int samples, int substeps = 4) {
  estimator.reset(0.0, angle(0.0));
  std::vector<double> out;
  for (int k = 1; k <= samples; ++k) {
    for (int i = 1; i <= substeps; ++i) {
      const double t = (k - 1) * kPeriod + i * kPeriod / substeps;
      estimator.feed(t, angle(t));
    }
    out.push_back(estimator.sample(k * kPeriod));
  }
  return out;
}

/// 1 mrad per count, 1 us timer: edge times are easy to compute by hand.
EncoderQuantizer milliradian() { return EncoderQuantizer(1.0e-3 * 180.0 / kPi); }

TEST(PulseTimingVelocityEstimator, HandComputedSlowRampUsesOneInterPeriod) {
  PulseTimingVelocityEstimator v(milliradian(), 1.0e-6, 0.02);
  // theta = 0.5 mrad + 1 rad/s t: edges at 0.5, 1.5, 2.5 ms; samples every 1/3 ms.
  const auto out = run(
      v, [](double t) { return 0.5e-3 + t; }, 9);
  EXPECT_EQ(out[0], 0.0);  // 0.333 ms: no edge yet
  EXPECT_EQ(out[1], 0.0);  // 0.667 ms: first edge, a reference only
  EXPECT_EQ(out[2], 0.0);  // 1.0 ms: decay bound r / 0.5 ms = 2 rad/s cannot raise 0
  EXPECT_EQ(out[3], 0.0);
  EXPECT_NEAR(out[4], 1.0, 1e-9);  // 1.667 ms: edge at 1.5 ms, 1000 ticks after the first
  EXPECT_NEAR(out[5], 1.0, 1e-9);  // 2.0 ms: bound 2 rad/s, keeps 1
  EXPECT_NEAR(out[6], 1.0, 1e-9);  // 2.333 ms: bound 1.2 rad/s, keeps 1
  EXPECT_NEAR(out[7], 1.0, 1e-9);  // 2.667 ms: edge at 2.5 ms
  EXPECT_NEAR(v.last_edge_time(), 2.5e-3, 1e-12);
}

TEST(PulseTimingVelocityEstimator, EncodersReadingTheNearestCountHaveTheirEdgesHalfACountLower) {
  // Reading the nearest count, 1 mrad per count, theta = 1 rad/s t crosses the edges at 0.5,
  // 1.5, 2.5 mrad: the same times as the flooring encoder of the test above on 0.5 mrad + t.
  PulseTimingVelocityEstimator v(EncoderQuantizer(1.0e-3 * 180.0 / kPi, EncoderReading::kNearest),
                                 1.0e-6, 0.02);
  const auto out = run(
      v, [](double t) { return t; }, 9);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(out[k], 0.0) << k;
  for (int k = 4; k < 8; ++k) EXPECT_NEAR(out[k], 1.0, 1e-9) << k;
  EXPECT_NEAR(v.last_edge_time(), 2.5e-3, 1e-12);
  // And going down: from 0.4 mrad at -1 rad/s, count 0 is left at -0.5 mrad (t = 0.9 ms), then
  // -1.5 mrad (1.9 ms).
  const auto down = run(
      v, [](double t) { return 0.4e-3 - t; }, 7);
  EXPECT_NEAR(down[5], -1.0, 1e-9);  // 2.0 ms: the second edge gives the first inter-period
  EXPECT_NEAR(v.last_edge_time(), 1.9e-3, 1e-12);
}

TEST(PulseTimingVelocityEstimator, ConstantVelocityIsExactToTheTimerResolution) {
  const EncoderQuantizer q(0.018);
  const double r = q.resolution();
  const double tick = 1.0e-7;
  for (const double speed : {0.3, 2.0, 50.0, -7.0}) {
    PulseTimingVelocityEstimator v(q, tick, 0.02);
    const auto out = run(
        v, [&](double t) { return 1.0e-5 + speed * t; }, 600);
    // Each estimate spans whole inter-periods of at least r / |v| (or a window at high speed);
    // each of its two time stamps is floored by less than one tick.
    const double span = std::fmax(r / std::fabs(speed), kPeriod - 2.0 * r / std::fabs(speed));
    const double bound = tick / (span - tick);
    double worst = 0.0;
    for (std::size_t k = 30; k < out.size(); ++k) {
      worst = std::fmax(worst, std::fabs(out[k] / speed - 1.0));
    }
    EXPECT_LT(worst, bound) << "speed " << speed;
    EXPECT_GT(worst, 0.0);  // the tick is visible: the test is not vacuous
  }
  // With a 1e-12 s timer the same ramp is exact to interpolation round-off.
  PulseTimingVelocityEstimator fine(q, 1.0e-12, 0.02);
  const auto out = run(
      fine, [](double t) { return 1.0e-5 + 2.0 * t; }, 300);
  EXPECT_NEAR(out.back(), 2.0, 1e-6);
}

TEST(PulseTimingVelocityEstimator, ManySubStepsPerWindowGiveTheSameEstimates) {
  // 40 sub-steps per period overflow the 16-sample buffer: the estimates must not change.
  const EncoderQuantizer q(0.018);
  PulseTimingVelocityEstimator coarse(q, 1.0e-7, 0.02);
  PulseTimingVelocityEstimator fine(q, 1.0e-7, 0.02);
  const auto angle = [](double t) { return 0.3 * std::sin(2.0 * kPi * 4.0 * t); };
  const auto a = run(coarse, angle, 900, 4);
  const auto b = run(fine, angle, 900, 40);
  int differing = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    // Edge times interpolate between sub-steps: finer sub-steps move them by less than a tick
    // or two on this smooth motion.
    if (std::fabs(a[k] - b[k]) > 1e-3 * (1.0 + std::fabs(a[k]))) ++differing;
  }
  EXPECT_EQ(differing, 0);
  EXPECT_GT(*std::max_element(b.begin(), b.end()), 7.0);  // 0.3 * 2 pi * 4 = 7.5 rad/s peak
}

TEST(PulseTimingVelocityEstimator, AveragesSeveralInterPeriodsAtHighSpeed) {
  const EncoderQuantizer q(0.018);
  PulseTimingVelocityEstimator v(q, 1.0e-7, 0.02);
  // 40 rad/s: 42 edges per period. A sinusoidal wobble in the speed averages over the window.
  const auto out = run(
      v, [](double t) { return 40.0 * t; }, 100);
  EXPECT_NEAR(out.back(), 40.0, 40.0 * 1.0e-7 / (kPeriod * 0.9));
}

TEST(PulseTimingVelocityEstimator, DecaysAsResolutionOverTimeSinceTheLastEdgeThenTimesOut) {
  PulseTimingVelocityEstimator v(milliradian(), 1.0e-6, 0.02);
  // 1 rad/s until 1.6 ms (edges at 0.5 and 1.5 ms), then the shaft stops.
  const auto angle = [](double t) { return 0.5e-3 + std::fmin(t, 1.6e-3); };
  const auto out = run(v, angle, 90);
  EXPECT_NEAR(out[4], 1.0, 1e-9);                                      // 1.667 ms
  EXPECT_NEAR(out[7], 1.0e-3 / (8.0 / 3000.0 - 1.5e-3), 1e-9);         // 2.667 ms: 0.857 rad/s
  EXPECT_NEAR(out[8], 1.0e-3 / (3.0e-3 - 1.5e-3), 1e-9);               // 3.0 ms: 0.667 rad/s
  for (std::size_t k = 5; k < 59; ++k) EXPECT_LE(out[k + 1], out[k]);  // never grows
  // Timeout 20 ms after the last edge (at 1.5 ms): the sample at 21.67 ms reads zero.
  EXPECT_GT(out[63], 0.0);  // 21.33 ms
  EXPECT_EQ(out[64], 0.0);  // 21.67 ms
}

TEST(PulseTimingVelocityEstimator, ReversalRestartsTheInterPeriodInTheNewDirection) {
  PulseTimingVelocityEstimator v(milliradian(), 1.0e-6, 0.02);
  // Up at 1 rad/s until 3 ms (edges at 0.5, 1.5, 2.5 ms; 3.5 mrad at the turn), then down at
  // 1 rad/s: edges at 3.5 ms (crossing 3 mrad) and 4.5 ms (crossing 2 mrad).
  const auto angle = [](double t) {
    return t < 3.0e-3 ? 0.5e-3 + t : 0.5e-3 + 3.0e-3 - (t - 3.0e-3);
  };
  const auto out = run(v, angle, 18);
  EXPECT_NEAR(out[8], 1.0, 1e-9);  // 3.0 ms, still positive from the up ramp
  // The down edge at 3.5 ms (crossing 3 mrad) is a reference: the estimate drops to 0.
  EXPECT_EQ(out[10], 0.0);  // 3.667 ms
  EXPECT_EQ(out[12], 0.0);  // 4.333 ms
  // Down edge at 4.5 ms (crossing 2 mrad), 1 ms after the reference.
  EXPECT_NEAR(out[13], -1.0, 1e-9);  // 4.667 ms
}

TEST(PulseTimingVelocityEstimator, RejectsANonPositiveTimer) {
  EXPECT_THROW(PulseTimingVelocityEstimator(milliradian(), 0.0, 0.02), ConfigError);
  EXPECT_THROW(PulseTimingVelocityEstimator(milliradian(), 1e-7, -1.0), ConfigError);
}

}  // namespace
}  // namespace seaforce
