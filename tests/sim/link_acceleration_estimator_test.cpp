#include "seaforce/sim/link_acceleration_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {
namespace {

constexpr double kPeriod = 1.0 / 3000.0;

TEST(LinkAccelerationEstimator, ConstantAccelerationGivesTheCriticallyDampedStep) {
  LinkAccelerationEstimator a(60.0, kPeriod);
  const double wn = 2.0 * kPi * 60.0;
  a.reset(0.0);
  for (int k = 1; k <= 200; ++k) {
    const double t = k * kPeriod;
    const double y = a.update(5.0 * t);  // omega = 5 rad/s^2 t
    EXPECT_NEAR(y, 5.0 * (1.0 - (1.0 + wn * t) * std::exp(-wn * t)), 1e-10) << k;
  }
}

TEST(LinkAccelerationEstimator, NeverOvershootsAVelocityStep) {
  LinkAccelerationEstimator a(60.0, kPeriod);
  a.reset(0.0);
  // A velocity step (an impact): the estimate is an impulse response, positive, no ringing.
  for (int k = 1; k <= 300; ++k) EXPECT_GE(a.update(1.0), 0.0) << k;
}

TEST(LinkAccelerationEstimator, RejectsANonPositiveCutoff) {
  EXPECT_THROW(LinkAccelerationEstimator(-60.0, kPeriod), ConfigError);
}

}  // namespace
}  // namespace seaforce
