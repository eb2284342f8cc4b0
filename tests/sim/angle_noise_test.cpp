#include "seaforce/sim/angle_noise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

TEST(AngleNoise, SeededDrawsRepeatAndHaveTheRequestedSpread) {
  AngleNoise a(1e-4, 9);
  AngleNoise b(1e-4, 9);
  AngleNoise c(1e-4, 10);
  double sum = 0.0;
  double sum_square = 0.0;
  bool differs = false;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double x = a.sample();
    ASSERT_EQ(x, b.sample());
    differs = differs || x != c.sample();
    sum += x;
    sum_square += x * x;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 1e-4 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_square / n), 1e-4, 1e-4 * 0.01);
  const double first = (a.reset(), a.sample());
  AngleNoise fresh(1e-4, 9);
  EXPECT_EQ(first, fresh.sample());
}

TEST(AngleNoise, ZeroSpreadIsExactlyZero) {
  AngleNoise a(0.0, 1);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.sample(), 0.0);
}

TEST(AngleNoise, RejectsANegativeSpread) { EXPECT_THROW(AngleNoise(-1.0, 1), ConfigError); }

}  // namespace
}  // namespace seaforce
