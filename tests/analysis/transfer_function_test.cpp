#include "seaforce/analysis/transfer_function.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <vector>

#include "seaforce/core/config_error.hpp"
#include "seaforce/core/numeric.hpp"

namespace seaforce {
namespace {

using Complex = std::complex<double>;

TEST(TransferFunction, FirstOrderLagAtItsCornerFrequency) {
  const double a = 20.0;
  const TransferFunction g{Polynomial{{1.0}}, Polynomial{{1.0, a}}};
  const FrequencyPoint p = frequency_response(g, a);
  EXPECT_NEAR(p.magnitude, 1.0 / (a * std::sqrt(2.0)), 1e-15);
  EXPECT_NEAR(p.magnitude_db, 20.0 * std::log10(1.0 / a) - 10.0 * std::log10(2.0), 1e-12);
  EXPECT_NEAR(p.phase, -kPi / 4.0, 1e-15);
  EXPECT_NEAR(dc_gain(g), 1.0 / a, 1e-15);
}

TEST(TransferFunction, BodeUnwrapsThePhaseOfATripleLag) {
  const TransferFunction g{Polynomial{{1.0}}, Polynomial{{1.0, 3.0, 3.0, 1.0}}};  // 1/(s+1)^3
  const auto points = bode(g, log_grid(0.01, 1000.0, 200));
  ASSERT_EQ(points.size(), 200u);
  EXPECT_NEAR(points.front().omega, 0.01, 1e-15);
  EXPECT_NEAR(points.back().omega, 1000.0, 1e-12);
  for (const auto& p : points) {
    EXPECT_NEAR(p.phase, -3.0 * std::atan(p.omega), 1e-12) << p.omega;
    EXPECT_NEAR(p.magnitude, std::pow(1.0 + p.omega * p.omega, -1.5), 1e-12 * p.magnitude + 1e-300);
  }
}

TEST(TransferFunction, PolesZerosAndStability) {
  const TransferFunction g{Polynomial{{1.0, -2.0}}, Polynomial{{1.0, 4.0, 3.0}}};
  const auto p = poles(g);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].real(), -3.0, 1e-14);
  EXPECT_NEAR(p[1].real(), -1.0, 1e-14);
  const auto z = zeros(g);
  ASSERT_EQ(z.size(), 1u);
  EXPECT_NEAR(z[0].real(), 2.0, 1e-14);
  EXPECT_TRUE(is_stable(g));  // a right half-plane zero does not matter
  EXPECT_FALSE(is_stable(TransferFunction{Polynomial{{1.0}}, Polynomial{{1.0, 0.0}}}));
  EXPECT_TRUE(std::isinf(dc_gain(TransferFunction{Polynomial{{1.0}}, Polynomial{{1.0, 0.0}}})));
}

TEST(TransferFunction, UnityFeedbackClosesTheLoop) {
  const double gain = 7.0;
  const TransferFunction loop{Polynomial{{gain}}, Polynomial{{1.0, 1.0, 0.0}}};  // K/(s(s+1))
  const TransferFunction closed = unity_feedback(loop);
  EXPECT_EQ(closed.denominator.coefficients, (std::vector<double>{1.0, 1.0, gain}));
  for (double w : {0.1, 1.0, 10.0}) {
    const Complex l = evaluate(loop, {0.0, w});
    const Complex expected = l / (1.0 + l);
    EXPECT_NEAR(std::abs(evaluate(closed, {0.0, w}) - expected), 0.0, 1e-14);
  }
  const TransferFunction twice = series(loop, loop);
  EXPECT_NEAR(std::abs(evaluate(twice, {0.0, 2.0}) - std::pow(evaluate(loop, {0.0, 2.0}), 2)), 0.0,
              1e-14);
}

TEST(TransferFunction, RealisationReproducesTheTransferFunction) {
  // Proper, with direct feed-through and a non-monic denominator.
  const TransferFunction g{Polynomial{{2.0, 1.0, 0.5, 3.0}}, Polynomial{{0.5, 2.0, 3.0, 1.0}}};
  const StateSpace ss = realize(g);
  ASSERT_EQ(ss.order(), 3u);
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  Eigen::RowVector3d c;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a(i, j) = ss.a(i, j);
    b(i) = ss.b[i];
    c(i) = ss.c[i];
  }
  for (const Complex s : {Complex{0.0, 0.3}, Complex{-0.2, 2.0}, Complex{1.0, 0.0}}) {
    const Eigen::Matrix3cd resolvent = s * Eigen::Matrix3cd::Identity() - a.cast<Complex>();
    const Complex value =
        (c.cast<Complex>() * resolvent.inverse() * b.cast<Complex>())(0, 0) + ss.d;
    EXPECT_NEAR(std::abs(value - evaluate(g, s)), 0.0, 1e-12) << s;
  }
  EXPECT_THROW((void)realize(TransferFunction{Polynomial{{1.0, 0.0, 0.0}}, Polynomial{{1.0, 1.0}}}),
               ConfigError);
}

TEST(TransferFunction, StepResponseOfAFirstOrderLagIsExactAtTheSamples) {
  const double tau = 0.05;
  const TransferFunction g{Polynomial{{1.0}}, Polynomial{{tau, 1.0}}};
  const TimeResponse r = step_response(g, 0.5, 1.0e-3);
  ASSERT_EQ(r.time.size(), 501u);
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    EXPECT_NEAR(r.value[k], 1.0 - std::exp(-r.time[k] / tau), 1e-13) << k;
  }
}

TEST(TransferFunction, StepResponseOvershootOfAnUnderdampedPair) {
  const double zeta = 0.3;
  const double omega = 40.0;
  const TransferFunction g{Polynomial{{omega * omega}},
                           Polynomial{{1.0, 2.0 * zeta * omega, omega * omega}}};
  const TimeResponse r = step_response(g, 1.0, 1.0e-4);
  double peak = 0.0;
  double peak_time = 0.0;
  for (std::size_t k = 0; k < r.value.size(); ++k) {
    if (r.value[k] > peak) {
      peak = r.value[k];
      peak_time = r.time[k];
    }
  }
  const double damped = omega * std::sqrt(1.0 - zeta * zeta);
  EXPECT_NEAR(peak - 1.0, std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta)), 1e-6);
  EXPECT_NEAR(peak_time, kPi / damped, 1.0e-4);
  EXPECT_NEAR(r.value.back(), 1.0, 1e-5);
}

TEST(TransferFunction, LogGridRejectsBadRanges) {
  EXPECT_THROW((void)log_grid(0.0, 1.0, 10), ConfigError);
  EXPECT_THROW((void)log_grid(1.0, 0.5, 10), ConfigError);
  EXPECT_THROW((void)log_grid(1.0, 10.0, 1), ConfigError);
}

}  // namespace
}  // namespace seaforce
