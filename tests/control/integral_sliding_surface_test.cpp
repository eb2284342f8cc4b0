#include "seaforce/control/integral_sliding_surface.hpp"

#include <gtest/gtest.h>

#include <random>

#include "control_test_support.hpp"
#include "seaforce/core/config_error.hpp"

namespace seaforce {
namespace {

using testing::kDt;

IntegralSlidingSurface make_surface(bool reinitialize, double threshold = 30.0) {
  IntegralSlidingSurface s;
  s.configure({100.0, 2500.0}, threshold, reinitialize, kDt);
  return s;
}

TEST(IntegralSlidingSurface, FirstUpdateStartsOnTheSurface) {
  const IntegralSlidingSurface surface = make_surface(true);
  IntegralSlidingSurface::State state;
  ControllerStatus status;
  const auto r = surface.update(state, 0.4, -3.0, status);
  EXPECT_TRUE(r.reinitialized);
  EXPECT_NEAR(r.w, 0.0, 1e-12);
  // Eq. (20), then one Euler step of the integral.
  EXPECT_NEAR(state.integral, -(-3.0 + 100.0 * 0.4) / 2500.0 + 0.4 * kDt, 1e-15);
}

TEST(IntegralSlidingSurface, WithoutReinitialisationTheIntegralStartsAtZero) {
  const IntegralSlidingSurface surface = make_surface(false);
  IntegralSlidingSurface::State state;
  ControllerStatus status;
  auto r = surface.update(state, 0.4, -3.0, status);
  EXPECT_FALSE(r.reinitialized);
  EXPECT_DOUBLE_EQ(r.w, -3.0 + 40.0);
  r = surface.update(state, 0.4, -3.0, status);
  EXPECT_DOUBLE_EQ(r.w, -3.0 + 40.0 + 2500.0 * 0.4 * kDt);
}

TEST(IntegralSlidingSurface, ReinitialisesOnlyBeyondTheThreshold) {
  const IntegralSlidingSurface surface = make_surface(true, 30.0);
  IntegralSlidingSurface::State state;
  ControllerStatus status;
  (void)surface.update(state, 0.0, 0.0, status);
  auto r = surface.update(state, 0.0, 29.0, status);  // |w| = 29 <= 30: kept
  EXPECT_FALSE(r.reinitialized);
  EXPECT_NEAR(r.w, 29.0, 1e-12);
  r = surface.update(state, 0.0, 31.0, status);  // 31 > 30: back on the surface
  EXPECT_TRUE(r.reinitialized);
  EXPECT_NEAR(r.w, 0.0, 1e-12);
}

TEST(IntegralSlidingSurface, ReinitialisationKeepsWWithinThresholdForRandomErrors) {
  const IntegralSlidingSurface surface = make_surface(true, 30.0);
  IntegralSlidingSurface::State state;
  ControllerStatus status;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> jump(0.0, 1.0);
  double e = 0.0;
  double e_dot = 0.0;
  int resets = 0;
  for (int i = 0; i < 100000; ++i) {
    // A random walk with occasional large jumps: both regimes are exercised.
    e += 0.01 * jump(rng) + (i % 997 == 0 ? 5.0 * jump(rng) : 0.0);
    e_dot = 0.95 * e_dot + 2.0 * jump(rng);
    const auto r = surface.update(state, e, e_dot, status);
    ASSERT_LE(std::abs(r.w), 30.0) << "sample " << i;
    resets += r.reinitialized ? 1 : 0;
  }
  EXPECT_GT(resets, 10);
  EXPECT_LT(resets, 100000 / 2);
}

TEST(IntegralSlidingSurface, HugeErrorsKeepTheIntegralFiniteAndBounded) {
  const IntegralSlidingSurface surface = make_surface(false);
  IntegralSlidingSurface::State state;
  ControllerStatus status;
  for (int i = 0; i < 10; ++i) (void)surface.update(state, 1e300, 0.0, status);
  EXPECT_TRUE(status.has(kStatusStateClamped));
  EXPECT_EQ(state.integral, IntegralSlidingSurface::kIntegralLimit);
}

TEST(IntegralSlidingSurface, ConfigureNamesTheBadField) {
  IntegralSlidingSurface s;
  try {
    s.configure({100.0, -1.0}, 30.0, true, kDt);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.lambda2 = -1"), std::string::npos);
  }
}

}  // namespace
}  // namespace seaforce
