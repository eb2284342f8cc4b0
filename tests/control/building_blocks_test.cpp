#include <gtest/gtest.h>

#include <cmath>

#include "seaforce/control/boundary_function.hpp"
#include "seaforce/control/first_order_filter.hpp"
#include "seaforce/control/reference_model.hpp"
#include "seaforce/control/sliding_surface.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {
namespace {

constexpr double kDt = 1.0 / 3000.0;

TEST(SlidingSurface, IsEq12) {
  const SlidingSurface s(100.0);
  EXPECT_DOUBLE_EQ(s.evaluate(0.1, -2.0), -2.0 + 10.0);
}

TEST(BoundaryFunction, LinearIsEq7AndSignOutsideTheLayer) {
  const LinearBoundary h{20.0};
  EXPECT_DOUBLE_EQ(h(10.0), 0.5);
  EXPECT_DOUBLE_EQ(h(-20.0), -1.0);
  EXPECT_DOUBLE_EQ(h(25.0), 1.0);
  EXPECT_DOUBLE_EQ(h(-1e300), -1.0);
  EXPECT_EQ(h(kNaN), 0.0);
  EXPECT_TRUE(h.inside(-20.0));
  EXPECT_FALSE(h.inside(20.5));
  EXPECT_DOUBLE_EQ(h.clip(35.0), 20.0);
  EXPECT_DOUBLE_EQ(h.clip(-3.0), -3.0);
  EXPECT_EQ(SignBoundary{}(-0.001), -1.0);
  EXPECT_EQ(SignBoundary{}(0.0), 0.0);
}

TEST(FirstOrderFilter, LowPassStepResponseIsExactAtTheSamples) {
  const double cutoff = 50.0;
  const FirstOrderFilter f = FirstOrderFilter::low_pass(cutoff, kDt);
  double y = 0.0;
  for (int n = 1; n <= 300; ++n) {
    y = f.next(y, 1.0);
    EXPECT_NEAR(y, 1.0 - std::exp(-2.0 * kPi * cutoff * n * kDt), 1e-12);
  }
}

TEST(FirstOrderFilter, ZeroCutoffPassesThrough) {
  const FirstOrderFilter f = FirstOrderFilter::low_pass(0.0, kDt);
  EXPECT_EQ(f.next(5.0, -3.0), -3.0);
}

TEST(FirstOrderFilter, LeakyIntegratorSettlesOnInputOverRolloff) {
  const double rolloff = 1.0;
  const double omega = 2.0 * kPi * rolloff;
  const FirstOrderFilter f = FirstOrderFilter::leaky_integrator(rolloff, kDt);
  double x = 0.0;
  for (int n = 1; n <= 6000; ++n) {
    x = f.next(x, 0.3);
    ASSERT_NEAR(x, 0.3 / omega * (1.0 - std::exp(-omega * n * kDt)), 1e-12);
  }
}

TEST(FirstOrderFilter, ZeroRolloffIsAPureIntegrator) {
  const FirstOrderFilter f = FirstOrderFilter::leaky_integrator(0.0, kDt);
  double x = 0.0;
  for (int n = 0; n < 3000; ++n) x = f.next(x, 2.0);
  EXPECT_NEAR(x, 2.0, 1e-9);
}

TEST(ReferenceModel, StepResponseIsTheExactCriticallyDampedOne) {
  ReferenceModel m;
  m.configure(8.0, kDt);
  const double omega = 2.0 * kPi * 8.0;
  EXPECT_NEAR(m.lambda1(), 2.0 * omega, 1e-12);
  EXPECT_NEAR(m.lambda2(), omega * omega, 1e-9);
  ReferenceModel::State s;
  for (int n = 0; n <= 1500; ++n) {
    const double t = n * kDt;
    const ReferenceModel::Sample y = m.evaluate(s, 0.5);
    ASSERT_NEAR(y.tau_r, 0.5 * (1.0 - (1.0 + omega * t) * std::exp(-omega * t)), 1e-12);
    ASSERT_NEAR(y.tau_r_dot, 0.5 * omega * omega * t * std::exp(-omega * t), 1e-9);
    ASSERT_NEAR(y.tau_r_ddot, 0.5 * omega * omega * (1.0 - omega * t) * std::exp(-omega * t), 1e-6);
    s = m.advance(s, 0.5);
  }
}

TEST(ReferenceModel, NeverOvershootsABoundedInput) {
  ReferenceModel m;
  m.configure(8.0, kDt);
  ReferenceModel::State s;
  double peak = 0.0;
  for (int n = 0; n < 30000; ++n) {
    const double r = (n / 700) % 2 == 0 ? 1.0 : -1.0;  // a square wave of amplitude 1
    s = m.advance(s, r);
    peak = std::max(peak, std::abs(s.tau_r));
  }
  EXPECT_LE(peak, 1.0 + 1e-12);
}

}  // namespace
}  // namespace seaforce
