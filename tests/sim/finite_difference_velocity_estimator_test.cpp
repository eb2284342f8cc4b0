#include "seaforce/sim/finite_difference_velocity_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"
#include "seaforce/sim/encoder_quantizer.hpp"

namespace seaforce {
namespace {

constexpr double kPeriod = 1.0 / 3000.0;

TEST(FiniteDifferenceVelocityEstimator, RampResponseIsTheFirstOrderStep) {
  FiniteDifferenceVelocityEstimator v(500.0, kPeriod);
  const double a = std::exp(-2.0 * kPi * 500.0 * kPeriod);
  EXPECT_NEAR(v.pole(), a, 1e-15);
  v.reset(0.0);
  for (int k = 1; k <= 20; ++k) {
    const double y = v.update(2.0 * k * kPeriod);
    EXPECT_NEAR(y, 2.0 * (1.0 - std::pow(a, k)), 1e-12) << k;
  }
}

TEST(FiniteDifferenceVelocityEstimator, QuantisedSlowMotionJumpsByCountsPerPeriod) {
  const EncoderQuantizer q(0.018);
  const double r = q.resolution();
  FiniteDifferenceVelocityEstimator v(1.0e5, kPeriod);  // filter out of the way: a ~ 0
  v.reset(q.quantize(0.0));
  // 0.1 rad/s is 0.106 counts per period: the raw difference is 0 or r / T = 0.94 rad/s.
  double mean = 0.0;
  const int n = 3000;
  for (int k = 1; k <= n; ++k) {
    const double y = v.update(q.quantize(1.0e-6 + 0.1 * k * kPeriod));
    EXPECT_TRUE(std::fabs(y) < 1e-9 || std::fabs(y - r / kPeriod) < 1e-6) << y;
    mean += y / n;
  }
  EXPECT_NEAR(mean, 0.1, r / (n * kPeriod));
}

TEST(FiniteDifferenceVelocityEstimator, RejectsANonPositiveCutoff) {
  EXPECT_THROW(FiniteDifferenceVelocityEstimator(0.0, kPeriod), ConfigError);
}

}  // namespace
}  // namespace seaforce
