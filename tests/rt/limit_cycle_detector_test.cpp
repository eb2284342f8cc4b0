// The limit-cycle check on its own: a sustained oscillation above the corner trips within the
// time its averaging states; tracking below the loop's bandwidth, a step and short bursts do not.

#include "seaforce/rt/limit_cycle_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/numeric.hpp"

namespace seaforce::rt {
namespace {

constexpr double kRate = 3000.0;

LimitCycleDetector detector() {
  LimitCycleDetector d;
  d.configure({100.0, 1.0, 0.05}, 1.0 / kRate);  // the defaults at 3 kHz, 2 Nm
  return d;
}

/// Samples of amplitude * sin(2 pi f t) until the detector trips; -1 if it never does.
int samples_to_trip(double frequency, double amplitude, int limit) {
  LimitCycleDetector d = detector();
  for (int n = 0; n < limit; ++n) {
    if (d.update(amplitude * std::sin(2.0 * kPi * frequency * n / kRate))) return n;
  }
  return -1;
}

TEST(LimitCycleDetector, ASustainedChatterAboveTheCornerTripsWithinTheStatedTime) {
  // 339 Hz at 2 Nm (the case): high-passed RMS 1.41 Nm, so the average reaches 1 Nm
  // after -0.05 ln(1 - (1 / 1.41)^2) = 35 ms (104 samples).
  const int n = samples_to_trip(339.0, 2.0, 3000);
  ASSERT_GE(n, 0);
  EXPECT_LE(n, 110);
  // A smaller one at 1.6 Nm (RMS 1.13) takes longer: -0.05 ln(1 - 0.78) = 76 ms.
  const int small = samples_to_trip(339.0, 1.6, 3000);
  ASSERT_GE(small, 0);
  EXPECT_GT(small, n);
  EXPECT_LE(small, 240);
}

TEST(LimitCycleDetector, TrackingBelowTheBandwidthNeverTrips) {
  EXPECT_EQ(samples_to_trip(4.0, 2.0, 30000), -1);    // the shipped 4 Hz reference at full scale
  EXPECT_EQ(samples_to_trip(25.0, 2.0, 30000), -1);   // at the loop's crossover
  EXPECT_EQ(samples_to_trip(339.0, 1.4, 30000), -1);  // RMS 0.99 Nm: below the limit
}

TEST(LimitCycleDetector, AStepIsABurstNotALimitCycle) {
  LimitCycleDetector d = detector();
  double peak = 0.0;
  for (int n = 0; n < 3000; ++n) {
    EXPECT_FALSE(d.update(n < 1500 ? -2.0 : 2.0)) << "sample " << n;  // a 4 Nm step
    peak = std::max(peak, d.rms());
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(d.rms(), 0.01 * peak) << "the power decays once the step is over";
}

TEST(LimitCycleDetector, ResetForgetsThePower) {
  LimitCycleDetector d = detector();
  for (int n = 0; n < 300; ++n) (void)d.update(n % 2 == 0 ? 2.0 : -2.0);
  EXPECT_GT(d.rms(), 1.0);
  d.reset();
  EXPECT_EQ(d.rms(), 0.0);
  EXPECT_FALSE(d.update(1.0)) << "the first command after a reset is a level, not a step";
}

}  // namespace
}  // namespace seaforce::rt
