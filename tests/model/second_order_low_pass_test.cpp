#include "seaforce/model/second_order_low_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

TEST(SecondOrderLowPass, CriticallyDampedStepResponseIsExactAtTheSamples) {
  const double wn = 2.0 * 3.14159265358979 * 60.0;
  const double dt = 1.0 / 3000.0;
  SecondOrderLowPass f(wn, 1.0, dt);
  for (int k = 1; k <= 300; ++k) {
    const double y = f.update(1.0);
    const double t = k * dt;
    EXPECT_NEAR(y, 1.0 - (1.0 + wn * t) * std::exp(-wn * t), 1e-12) << k;
  }
}

TEST(SecondOrderLowPass, StationaryVarianceMatchesASimulatedNoiseRun) {
  SecondOrderLowPass f(2.0 * 3.14159265358979 * 5.0, 1.0 / std::sqrt(2.0), 1e-3);
  const double predicted = f.stationary_covariance()[0];
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  double sum = 0.0;
  const int n = 400000;
  for (int i = 0; i < 2000; ++i) f.update(normal(rng));
  for (int i = 0; i < n; ++i) {
    const double y = f.update(normal(rng));
    sum += y * y;
  }
  // 400 s of a 5 Hz process: ~2000 correlation times, a few percent of sampling error.
  EXPECT_NEAR(sum / n / predicted, 1.0, 0.05);
}

TEST(SecondOrderLowPass, RejectsNonPositiveParametersNamingTheField) {
  try {
    SecondOrderLowPass f(-1.0, 1.0, 1e-3, "sensors.acceleration_filter");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("sensors.acceleration_filter.natural_frequency = -1"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace seaforce
